// Small file helpers shared by the readers: existence, readability, sizes, byte ranges, extensions.
#include "file_access.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace arsurf::io::detail {

namespace fs = std::filesystem;

std::string displayName(const fs::path& path) {
  return path.string();
}

core::Status checkReadableFile(const fs::path& path) {
  const std::string name = displayName(path);
  if (path.empty()) return core::makeError("no file name given");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) return core::makeError(name + ": no such file");
  if (fs::is_directory(st)) return core::makeError(name + ": is a directory, not a file");
  if (!fs::is_regular_file(st)) return core::makeError(name + ": is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::makeError(name + ": cannot be opened for reading: " + std::strerror(errno));
  return {};
}

core::Result<std::uint64_t> fileSize(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return core::makeError(displayName(path) + ": cannot get the file size: " + ec.message());
  return static_cast<std::uint64_t>(size);
}

core::Result<std::string> readBytes(const fs::path& path, std::uint64_t offset, std::uint64_t count) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::makeError(displayName(path) + ": cannot be opened for reading: " + std::strerror(errno));
  in.seekg(static_cast<std::streamoff>(offset));
  if (!in) return core::makeError(displayName(path) + ": cannot seek to byte " + std::to_string(offset));
  std::string bytes(count, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(count));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return core::makeError(displayName(path) + ": read error at byte " + std::to_string(offset));
  return bytes;
}

std::string lowerExtension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace arsurf::io::detail
