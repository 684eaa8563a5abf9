// libFuzzer target: readRgbd on any bytes as a depth image — PNG, PGM or TIFF by the first bytes, as a user's file
// would be named — an error or a cloud, never a crash or a hang.
#include <cstring>

#include "arsurf/io/cloud_io.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const char* ext = ".png";
  if (size >= 2 && data[0] == 'P') ext = ".pgm";
  if (size >= 2 && (std::memcmp(data, "II", 2) == 0 || std::memcmp(data, "MM", 2) == 0)) ext = ".tiff";
  (void)arsurf::io::readRgbd(arsurf::fuzz::inputFile(data, size, ext));
  return 0;
}
