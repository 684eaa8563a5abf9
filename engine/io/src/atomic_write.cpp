// writeAtomically: write to a temporary file beside the target, then rename it over the target when complete.
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "arsurf/io/cloud_io.h"
#include "file_access.h"

namespace arsurf::io {

namespace fs = std::filesystem;

// Readers of `path` see the old file or the new one, never a half-written one; a failed write removes its
// temporary. (rename() gives atomic replacement; durability across power loss, fsync, is not a goal here.)
core::Status writeAtomically(const fs::path& path, const std::function<core::Status(std::ostream&)>& write,
                             bool binary) {
  const std::string name = detail::displayName(path);
  if (path.empty()) return core::makeError("no output file name given");
  if (!write) return core::makeError(name + ": nothing to write (no write function given)");
  if (!path.has_filename()) return core::makeError(name + ": is a folder, not a file name");

  // The temporary file must be in the same folder: rename() is atomic only within one file system.
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    return core::makeError(name + ": cannot write: folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(path, ec)) return core::makeError(name + ": is a directory, not a file");

  static std::atomic<unsigned long long> counter{0};
  std::string tmpName = ".";  // hidden, and named after the target so a left-over is recognisable
  tmpName += path.filename().string();
  tmpName += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
  const fs::path tmp = folder / tmpName;

  core::Status status;
  {
    std::ofstream os(tmp,
                     binary ? std::ios::out | std::ios::binary | std::ios::trunc : std::ios::out | std::ios::trunc);
    if (!os)
      return core::makeError(name + ": cannot create a temporary file in '" + folder.string() +
                             "': " + std::strerror(errno));
    try {
      status = write(os);
    } catch (const std::exception& e) {
      status = core::makeError(name + ": writing failed: " + e.what());
    } catch (...) {
      status = core::makeError(name + ": writing failed (unknown exception)");
    }
    if (status) {
      os.flush();
      if (!os) status = core::makeError(name + ": writing failed (disk full?)");
    }
    os.close();
    if (status && os.fail()) status = core::makeError(name + ": closing the written file failed (disk full?)");
  }
  if (!status) {
    fs::remove(tmp, ec);
    return status;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    return core::makeError(name + ": cannot move the written file into place: " + ec.message());
  }
  return {};
}

core::Status writeTextAtomically(const std::filesystem::path& path, const std::string& text) {
  return writeAtomically(
      path,
      [&](std::ostream& os) -> core::Status {
        os << text;
        return {};
      },
      false);
}

}  // namespace arsurf::io
