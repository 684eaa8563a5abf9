// Small file helpers shared by the readers: "is this a readable regular file", whole-file and byte-range reads that
// never block on a FIFO or a device, files named by a model or a list confined to its folder, extensions.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "arsurf/core/limits.h"
#include "arsurf/core/result.h"
#include "arsurf/io/cloud_io.h"

namespace arsurf::io::detail {

// The path as messages show it (the caller's spelling, so the user recognises it).
std::string displayName(const std::filesystem::path& path);

// Ok when `path` is an existing regular file that can be opened for reading; else an error naming it and saying
// which of those it is not ("no such file", "is a directory", "is not a regular file", "cannot be opened").
core::Status checkReadableFile(const std::filesystem::path& path);

// A file descriptor that closes itself.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd();
  int get() const { return fd_; }
  int release() {  // the descriptor, no longer closed by this object
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }

 private:
  int fd_ = -1;
};

// Opens `path` for reading and refuses anything but a regular file, checked on the opened descriptor (fstat), so
// that nothing can be swapped in between the check and the read. O_NONBLOCK: a FIFO or a device makes open()
// return at once, and is then refused, instead of waiting forever for a writer.
core::Result<UniqueFd> openRegularFile(const std::filesystem::path& path);

// The file's size in bytes, or an error naming the file.
core::Result<std::uint64_t> fileSize(const std::filesystem::path& path);

// One read of at most `count` bytes at `offset` from an open file into `into` (retried when a signal interrupts it):
// the bytes read, 0 at the end of the file, or an error naming the file and the offset.
core::Result<std::size_t> readSome(int fd, const std::string& name, std::uint64_t offset, char* into,
                                   std::size_t count);

// Reads `count` bytes from `offset` (fewer when the file ends first), or an error naming the file.
core::Result<std::string> readBytes(const std::filesystem::path& path, std::uint64_t offset, std::uint64_t count);

// The whole of a regular file; a file larger than `maxBytes` is an error naming it and the limit.
core::Result<std::string> readWholeFile(const std::filesystem::path& path,
                                        std::uint64_t maxBytes = core::limits::kMaxWholeFileBytes);

// The file that a model (a glTF buffer or image) or a list of frames names by `relative`, inside `folder`, the
// folder of the file that names it. Refused, with a message that starts with `what` and quotes the name: an empty
// name, an absolute path, a ".." component, a control character, a path that leaves `folder` through a symbolic
// link, and a file that does not exist there (no other folder is tried, the working directory least of all).
// Returns the path with its links resolved, inside the resolved `folder`.
core::Result<std::filesystem::path> confinedPath(const std::filesystem::path& folder, std::string_view relative,
                                                 const std::string& what);
// The checks of confinedPath that need no file system (empty, absolute, "..", control characters): for a list of
// names checked when it is read, each resolved with confinedPath when it is used.
core::Status checkConfinedName(std::string_view relative, const std::string& what);

using io::lowerExtension;  // cloud_io.h

}  // namespace arsurf::io::detail
