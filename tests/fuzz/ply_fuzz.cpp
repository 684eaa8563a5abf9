// libFuzzer target: readCloud on any bytes as a .ply file — an error or a cloud, never a crash or a hang.
#include "arsurf/io/cloud_io.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  (void)arsurf::io::readCloud(arsurf::fuzz::inputFile(data, size, ".ply"));
  return 0;
}
