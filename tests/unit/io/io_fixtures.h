// Test helpers for arsurf_io: writing small PCD / PLY files byte by byte, so each test controls every header line.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace arsurf::test {

inline void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes(static_cast<std::size_t>(std::max<std::streamoff>(0, in.tellg())), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return bytes;
}

// A PCD header; `fields`, `size`, `type`, `count` are the header lines' values ("x y z", "4 4 4", ...).
inline std::string pcdHeader(const std::string& fields, const std::string& size, const std::string& type,
                             const std::string& count, std::uint64_t width, std::uint64_t height, std::uint64_t points,
                             const std::string& data, const std::string& viewpoint = "0 0 0 1 0 0 0") {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " +
         type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height) +
         "\nVIEWPOINT " + viewpoint + "\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

template <class T>
void append(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}

// An LZF stream of literal runs only (control byte c < 32 = "copy the next c + 1 bytes"), which every LZF decoder,
// PCL's included, must accept: enough to make binary_compressed files without a compressor.
inline std::string lzfLiterals(const std::string& raw) {
  std::string out;
  for (std::size_t i = 0; i < raw.size(); i += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - i);
    out.push_back(static_cast<char>(n - 1));
    out.append(raw, i, n);
  }
  return out;
}

// Points x y z as float, one per row.
struct XyzPoint {
  float x, y, z;
};

// The binary body of FIELDS x y z (packed, point after point).
inline std::string xyzBinary(const std::vector<XyzPoint>& pts) {
  std::string out;
  for (const auto& p : pts) {
    append(out, p.x);
    append(out, p.y);
    append(out, p.z);
  }
  return out;
}

// The binary_compressed body of FIELDS x y z: the field-after-field layout (all x, all y, all z), LZF-compressed,
// preceded by the compressed and uncompressed sizes.
inline std::string xyzCompressed(const std::vector<XyzPoint>& pts) {
  std::string raw;
  for (const auto& p : pts) append(raw, p.x);
  for (const auto& p : pts) append(raw, p.y);
  for (const auto& p : pts) append(raw, p.z);
  const std::string lzf = lzfLiterals(raw);
  std::string out;
  append(out, static_cast<std::uint32_t>(lzf.size()));
  append(out, static_cast<std::uint32_t>(raw.size()));
  return out + lzf;
}

}  // namespace arsurf::test
