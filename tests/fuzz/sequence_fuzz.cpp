// libFuzzer target: a recording's frame list (rgbd.match or associations.txt) from any bytes, opened with
// openSequence and every frame loaded — an error or frames read from inside the recording's folder, never a byte
// of a file outside it, a crash or a hang.
//
// Once per process it lays out   ROOT/outside/secret_depth.pgm, secret_rgb.ppm   (4242 mm; colour 13, 37, 42)
//                                ROOT/outside/seq/inside_depth.pgm, inside_rgb.ppm (depth 1000 mm)
//                                ROOT/outside/seq/link_depth.pgm -> ../secret_depth.pgm
// and traps when a loaded frame holds a point at 4.242 m or that colour: the secret was read. The first byte of an input picks the
// list's name (even: rgbd.match, odd: associations.txt); "@ROOT@" in the rest is replaced by ROOT, so that the
// seeds can name the secret by its absolute path.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "arsurf/io/sequence.h"

namespace {

namespace fs = std::filesystem;

constexpr int kW = 8, kH = 6;

void writeDepth(const fs::path& p, std::uint16_t mm) {
  std::ofstream os(p, std::ios::binary);
  os << "P5\n" << kW << " " << kH << "\n65535\n";
  for (int i = 0; i < kW * kH; ++i) os.put(char(mm >> 8)).put(char(mm & 0xff));  // big-endian, as Netpbm defines
}

void writeColour(const fs::path& p, char r, char g, char b) {
  std::ofstream os(p, std::ios::binary);
  os << "P6\n" << kW << " " << kH << "\n255\n";
  for (int i = 0; i < kW * kH; ++i) os.put(r).put(g).put(b);
}

const fs::path& root() {
  static const fs::path r = [] {
    const fs::path base = fs::temp_directory_path() / ("arsurf-seqfuzz-" + std::to_string(::getpid()));
    fs::create_directories(base / "outside" / "seq");
    writeDepth(base / "outside" / "secret_depth.pgm", 4242);
    writeColour(base / "outside" / "secret_rgb.ppm", 13, 37, 42);
    writeDepth(base / "outside" / "seq" / "inside_depth.pgm", 1000);
    writeColour(base / "outside" / "seq" / "inside_rgb.ppm", char(200), 100, 50);
    std::error_code ec;
    fs::create_symlink("../secret_depth.pgm", base / "outside" / "seq" / "link_depth.pgm", ec);
    return base;
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fs::path seq = root() / "outside" / "seq";
  std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  for (std::size_t at = text.find("@ROOT@"); at != std::string::npos; at = text.find("@ROOT@", at))
    text.replace(at, 6, root().string());
  const bool redwood = data[0] % 2 == 0;
  std::error_code ec;
  fs::remove(seq / "rgbd.match", ec);
  fs::remove(seq / "associations.txt", ec);
  std::ofstream(seq / (redwood ? "rgbd.match" : "associations.txt"), std::ios::binary) << text;

  auto sequence = arsurf::io::openSequence(seq);
  if (!sequence) return 0;
  for (std::size_t k = 0; k < sequence->size() && k < 64; ++k) {
    auto cloud = sequence->load(k);
    if (!cloud) continue;
    for (const auto& p : cloud->positions)
      if (std::isfinite(p.z()) && std::abs(p.z() - 4.242f) < 1e-3f) __builtin_trap();  // the secret's depth
    for (const auto& c : cloud->colors)
      if (c.r == 13 && c.g == 37 && c.b == 42) __builtin_trap();  // the secret's colour
  }
  return 0;
}
