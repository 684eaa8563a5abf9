// The files one command writes, all or nothing: each is claimed before the work starts (so an output that cannot be
// written is refused before anything is spent or written), written to a temporary file beside it, and moved into
// place with the others only when every one of them was written.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "arsurf/core/result.h"

namespace arsurf::io {

// A file's content: writes it to `os`. `name` is the file as messages call it; errors start with it.
using Writer = std::function<core::Status(std::ostream& os, const std::string& name)>;

// A Writer of text already in memory (JSON).
Writer textWriter(std::string text);

// The outputs of one run.
//
// Targets: a path that does not exist, or names a regular file (through symbolic links, which stay as they are:
// the file they point to is replaced), gets a temporary file in the same folder (".arsurf-XXXXXX", short enough
// for any file name, created with O_EXCL) that commit() renames over it: readers see the old file or the new one,
// never half of one. A target that exists but is no regular file is never renamed over (as root, `--json
// /dev/null` would otherwise replace the system's /dev/null): a character device (/dev/null, a terminal) or a FIFO
// with a reader is written through, at commit(); a FIFO that nothing reads, a socket, a block device or a
// directory is refused. "-" is standard output, also written at commit(). Streams are written before any file is
// renamed, so a stream that fails leaves every file as it was (what already went down a stream cannot be undone).
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();  // removes every temporary file not committed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // Claims `path` as an output, now: checks it and creates its temporary file (which proves the folder exists and
  // can be written). An empty path is claimed as nothing (Ok, and write()/commit() skip it), so a command can claim
  // its optional outputs alike. The same file claimed twice is an error.
  core::Status claim(const std::filesystem::path& path);

  // Writes `path`'s content (claimed before) to its temporary file, or keeps it for a stream. Errors name the file
  // and say what failed (a full disk: "No space left on device").
  core::Status write(const std::filesystem::path& path, const Writer& writer);

  // Moves every output into place. Every claimed output must have been written.
  core::Status commit();

 private:
  struct Slot;
  Slot* find(const std::filesystem::path& path);
  std::vector<std::unique_ptr<Slot>> slots_;
};

// The descriptor that "-" writes to: the process's standard output as it was on the first call. That first call
// also points file descriptor 1 at standard error, so that what the command prints for the user goes there and
// only the data goes down the pipe (`arsurf detect x.pcd --json - | jq`).
int standardOutputForData();

// One output on its own: OutputSet with a single claim, write and commit.
core::Status writeAtomically(const std::filesystem::path& path, const Writer& writer);
core::Status writeAtomically(const std::filesystem::path& path, const std::function<core::Status(std::ostream&)>& write);
core::Status writeTextAtomically(const std::filesystem::path& path, const std::string& text);

}  // namespace arsurf::io
