// Small file helpers shared by the readers: existence, readability, sizes, byte ranges that never block, names
// confined to a folder, extensions.
#include "file_access.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

#include "arsurf/core/parse.h"
#include "arsurf/io/text_file.h"

namespace arsurf::io::detail {

namespace fs = std::filesystem;

std::string displayName(const fs::path& path) {
  return path.string();
}

UniqueFd& UniqueFd::operator=(UniqueFd&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) ::close(fd_);
}

core::Status checkReadableFile(const fs::path& path) {
  if (path.empty()) return core::makeError("no file name given");
  auto fd = openRegularFile(path);  // says which it is not: there, a file, readable
  if (!fd) return fd.error();
  return {};
}

core::Result<UniqueFd> openRegularFile(const fs::path& path) {
  const std::string name = displayName(path);
  UniqueFd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    const int e = errno;
    if (e == ENOENT) return core::makeError(name + ": no such file");
    return core::makeError(name + ": cannot be opened for reading: " + std::strerror(e));
  }
  struct stat st{};
  if (::fstat(fd.get(), &st) != 0) return core::makeError(name + ": cannot be examined: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return core::makeError(name + ": is a directory, not a file");
  if (!S_ISREG(st.st_mode))
    return core::makeError(name + ": is not a regular file (" +
                           (S_ISFIFO(st.st_mode)  ? "a FIFO"
                            : S_ISCHR(st.st_mode) ? "a character device"
                            : S_ISBLK(st.st_mode) ? "a block device"
                            : S_ISSOCK(st.st_mode) ? "a socket"
                                                   : "not a file") +
                           ")");
  // Reads block as usual from here on (O_NONBLOCK only kept open() from waiting; a regular file never blocks).
  ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
  return fd;
}

core::Result<std::uint64_t> fileSize(const fs::path& path) {
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (ec) return core::makeError(displayName(path) + ": cannot get the file size: " + ec.message());
  return static_cast<std::uint64_t>(size);
}

core::Result<std::size_t> readSome(int fd, const std::string& name, std::uint64_t offset, char* into,
                                   std::size_t count) {
  ssize_t n = 0;
  do n = ::pread(fd, into, count, static_cast<off_t>(offset));
  while (n < 0 && errno == EINTR);
  if (n < 0)
    return core::makeError(name + ": read error at byte " + std::to_string(offset) + ": " + std::strerror(errno));
  return static_cast<std::size_t>(n);
}

namespace {

// Reads up to `count` bytes at `offset` from an open file; fewer when it ends first.
core::Result<std::string> readAt(int fd, const std::string& name, std::uint64_t offset, std::uint64_t count) {
  std::string bytes(count, '\0');
  std::uint64_t got = 0;
  while (got < count) {
    auto n = readSome(fd, name, offset + got, bytes.data() + got,
                      static_cast<std::size_t>(std::min<std::uint64_t>(count - got, 1u << 30)));
    if (!n) return n.error();
    if (n.value() == 0) break;
    got += n.value();
  }
  bytes.resize(got);
  return bytes;
}

}  // namespace

core::Result<std::string> readBytes(const fs::path& path, std::uint64_t offset, std::uint64_t count) {
  auto fd = openRegularFile(path);
  if (!fd) return fd.error();
  struct stat st{};
  if (::fstat(fd->get(), &st) != 0) return core::makeError(displayName(path) + ": cannot be examined");
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  const std::uint64_t n = offset >= size ? 0 : std::min(count, size - offset);  // never allocate past the file
  return readAt(fd->get(), displayName(path), offset, n);
}

core::Result<std::string> readWholeFile(const fs::path& path, std::uint64_t maxBytes) {
  const std::string name = displayName(path);
  auto fd = openRegularFile(path);
  if (!fd) return fd.error();
  struct stat st{};
  if (::fstat(fd->get(), &st) != 0) return core::makeError(name + ": cannot be examined");
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  if (size > maxBytes)
    return core::makeError(name + ": is " + core::formatBytes(size) + ", more than the " + core::formatBytes(maxBytes) +
                           " arsurf reads of such a file");
  if (auto s = core::checkAllocation(size, name + ": reading the file"); !s) return s.error();
  return readAt(fd->get(), name, 0, size);
}

core::Status checkConfinedName(std::string_view relative, const std::string& what) {
  const std::string shown = core::quoted(relative, 120);
  if (relative.empty()) return core::makeError(what + ": an empty file name");
  for (const char c : relative)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return core::makeError(what + ": the file name " + shown + " holds a control character");
  if (relative.front() == '/' || relative.front() == '\\' ||
      (relative.size() >= 2 && std::isalpha(static_cast<unsigned char>(relative[0])) && relative[1] == ':'))
    return core::makeError(what + ": " + shown + " is an absolute path; a file it names must be in its own folder");
  // ".." anywhere, with either separator (a Windows-made file may use '\').
  for (std::size_t start = 0; start <= relative.size();) {
    std::size_t end = relative.find_first_of("/\\", start);
    if (end == std::string_view::npos) end = relative.size();
    if (relative.substr(start, end - start) == "..")
      return core::makeError(what + ": " + shown + " climbs out of its folder ('..'); a file it names must be in "
                             "its own folder");
    start = end + 1;
  }
  return {};
}

core::Result<fs::path> confinedPath(const fs::path& folder, std::string_view relative, const std::string& what) {
  if (auto s = checkConfinedName(relative, what); !s) return s.error();
  const std::string shown = core::quoted(relative, 120);
  std::error_code ec;
  const fs::path root = fs::canonical(folder.empty() ? fs::path(".") : folder, ec);
  if (ec) return core::makeError(what + ": its folder '" + folder.string() + "' cannot be resolved: " + ec.message());
  const fs::path joined = root / fs::path(std::string(relative));
  if (!fs::exists(fs::symlink_status(joined, ec)))
    return core::makeError(what + ": " + shown + " is not in " + root.string() + " (no such file)");
  const fs::path resolved = fs::canonical(joined, ec);
  if (ec) return core::makeError(what + ": " + shown + " cannot be resolved (" + ec.message() + ")");
  // Inside `root`: every component of root is the same leading component of the resolved path.
  auto r = root.begin();
  auto p = resolved.begin();
  for (; r != root.end(); ++r, ++p)
    if (p == resolved.end() || *p != *r)
      return core::makeError(what + ": " + shown + " leads out of its folder through a symbolic link (to " +
                             core::quoted(resolved.string(), 120) + ")");
  return resolved;
}

}  // namespace arsurf::io::detail

namespace arsurf::io {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

core::Result<std::string> readTextFile(const std::filesystem::path& path, std::uint64_t maxBytes) {
  return detail::readWholeFile(path, maxBytes);
}

}  // namespace arsurf::io
