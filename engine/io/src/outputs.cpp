// OutputSet: claiming, writing and committing the outputs of one command; writeAtomically for a single one.
#include "arsurf/io/outputs.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cassert>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <sstream>
#include <streambuf>

#include "file_access.h"

namespace arsurf::io {

namespace fs = std::filesystem;

namespace {

// Writes all `n` bytes at `p` to `fd` (write() may take fewer at a time): 0, or the errno of the failed write.
int writeFully(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

// A streambuf over a file descriptor: what the writers' std::ostream writes goes to the temporary file in 64 kB
// blocks, without a second copy of the whole output in memory. The first failed write() is kept (errno) and fails
// the stream.
class FdStreambuf final : public std::streambuf {
 public:
  explicit FdStreambuf(int fd) : fd_(fd) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!flush()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return flush() ? 0 : -1; }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (n >= static_cast<std::streamsize>(buffer_.size())) {  // large blocks go straight through
      if (!flush() || !writeAll(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

 private:
  bool flush() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = writeAll(pbase(), n);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return ok;
  }
  bool writeAll(const char* p, std::size_t n) {
    if (!error_) error_ = writeFully(fd_, p, n);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  std::array<char, 1 << 16> buffer_{};
};

// Runs `writer` into `os`, turning exceptions into errors.
core::Status runWriter(const Writer& writer, std::ostream& os, const std::string& name) {
  try {
    return writer(os, name);
  } catch (const std::bad_alloc&) {
    return core::makeError(name + ": writing failed: out of memory");
  } catch (const std::exception& e) {
    return core::makeError(name + ": writing failed: " + e.what());
  } catch (...) {
    return core::makeError(name + ": writing failed (unknown exception)");
  }
}

mode_t currentUmask() {
  // umask() can only be read by setting it; done once, before any thread of ours writes files.
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return mask;
}

// The temporary files claimed and not yet renamed or removed, for a signal's handler to remove: Ctrl-C during a long
// detection must not leave ".arsurf-XXXXXX" files in the user's folders. A fixed table of fixed-size names, since
// a signal handler may only touch what needs no allocation or lock (unlink() is async-signal-safe).
constexpr int kMaxPendingTemps = 16;
char pendingTemps[kMaxPendingTemps][4096];
std::atomic<bool> pendingUsed[kMaxPendingTemps];

extern "C" void removeTempsAndDie(int sig) {
  for (int i = 0; i < kMaxPendingTemps; ++i)
    if (pendingUsed[i].load()) ::unlink(pendingTemps[i]);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

// Installs the handler for the signals that end a run from outside (Ctrl-C, a closing terminal, kill), unless the
// program handles them itself (the viewer and live streams do, and then end through the OutputSet's destructor).
void installTempCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old{};
      if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_DFL) std::signal(sig, removeTempsAndDie);
    }
  });
}

// Blocks the signals the handler above handles, for the life of the guard: between a temporary file's creation and
// its entry in the table (a signal there left the file behind: a test that kills the run as soon as its files exist
// saw it on a loaded machine), and while a commit renames its files into place (a signal between two renames left
// one output written and not the other). A signal sent meanwhile is delivered when the guard ends. Signals are
// blocked for the calling thread: arsurf claims and commits outputs on the thread that runs the command, before
// it starts others or after they end.
class SignalsHeld {
 public:
  SignalsHeld() {
    sigset_t set;
    sigemptyset(&set);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&set, sig);
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
  }
  ~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }
  SignalsHeld(const SignalsHeld&) = delete;
  SignalsHeld& operator=(const SignalsHeld&) = delete;

 private:
  sigset_t old_;
};

int registerTemp(const std::string& path) {
  if (path.size() >= sizeof pendingTemps[0]) return -1;
  for (int i = 0; i < kMaxPendingTemps; ++i) {
    if (pendingUsed[i].load()) continue;
    std::memcpy(pendingTemps[i], path.c_str(), path.size() + 1);
    bool expected = false;
    if (pendingUsed[i].compare_exchange_strong(expected, true)) return i;
  }
  return -1;  // more at once than the table holds: the destructor still removes it, a signal may not
}

void unregisterTemp(int slot) {
  if (slot >= 0) pendingUsed[slot].store(false);
}

}  // namespace

struct OutputSet::Slot {
  fs::path path;           // as claimed
  std::string name;        // as messages call it
  bool stream = false;     // written through at commit (standard output, a device, a FIFO)
  fs::path target, temp;   // files: the file replaced (links resolved) and its temporary
  detail::UniqueFd fd;     // the temporary file, or the stream
  std::string pending;     // a stream's content until commit
  bool written = false;
  int registered = -1;     // its entry in the table a signal handler cleans up
};

OutputSet::OutputSet() = default;

OutputSet::~OutputSet() {
  for (const auto& s : slots_) {
    if (!s->stream && !s->temp.empty()) ::unlink(s->temp.c_str());
    unregisterTemp(s->registered);
  }
}

OutputSet::Slot* OutputSet::find(const fs::path& path) {
  for (auto& s : slots_)
    if (s->path == path) return s.get();
  return nullptr;
}

int standardOutputForData() {
  static const int fd = [] {
    std::fflush(stdout);
    const int data = ::fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 3);
    ::dup2(STDERR_FILENO, STDOUT_FILENO);
    return data;
  }();
  return fd;
}

core::Status OutputSet::claim(const fs::path& path) {
  if (path.empty()) return {};
  const std::string name = detail::displayName(path);
  auto slot = std::make_unique<Slot>();
  slot->path = path;
  slot->name = name;

  if (path == "-") {
    slot->stream = true;
    const int fd = standardOutputForData();
    if (fd < 0) return core::makeError("-: standard output is closed");
    slot->fd = detail::UniqueFd(::fcntl(fd, F_DUPFD_CLOEXEC, 3));
  } else {
    if (!path.has_filename()) return core::makeError(name + ": is a folder, not a file name");
    struct stat st{};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (!exists && errno != ENOENT)
      return core::makeError(name + ": cannot be examined: " + std::strerror(errno));
    if (exists && S_ISDIR(st.st_mode)) return core::makeError(name + ": is a directory, not a file");
    if (exists && !S_ISREG(st.st_mode)) {
      // Written through, never replaced. O_NONBLOCK: opening a FIFO that nothing reads fails (ENXIO) instead of
      // waiting for a reader forever.
      if (!S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode))
        return core::makeError(name + ": is not a regular file, a device or a FIFO; arsurf does not write there");
      detail::UniqueFd fd(::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
      if (fd.get() < 0)
        return core::makeError(name + (errno == ENXIO ? std::string(": is a FIFO that nothing reads")
                                                      : ": cannot be opened for writing: " + std::string(std::strerror(errno))));
      ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
      slot->stream = true;
      slot->fd = std::move(fd);
    } else {
      // A regular file (through its links) or a new one. Links are resolved so that the rename replaces the file
      // they point to, not the link.
      std::error_code ec;
      slot->target = exists ? fs::canonical(path, ec) : fs::weakly_canonical(fs::absolute(path, ec), ec);
      if (ec) return core::makeError(name + ": cannot be resolved: " + ec.message());
      const fs::path folder = slot->target.parent_path();
      if (!fs::is_directory(folder, ec))
        return core::makeError(name + ": cannot write: folder '" + path.parent_path().string() + "' does not exist");
      std::string temp = (folder / ".arsurf-XXXXXX").string();
      installTempCleanup();
      const SignalsHeld held;  // the file exists only once the handler knows it
      const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
      if (fd < 0)
        return core::makeError(name + ": cannot create a file in '" + folder.string() + "': " + std::strerror(errno));
      slot->fd = detail::UniqueFd(fd);
      slot->temp = temp;
      slot->registered = registerTemp(temp);
      // mkstemp makes the file 0600; the output gets the mode a new file gets (or the replaced file's).
      ::fchmod(fd, exists ? (st.st_mode & 07777) : (0666 & ~currentUmask()));
    }
  }
  for (const auto& s : slots_) {
    const bool same = slot->stream ? s->path == path : (!s->stream && s->target == slot->target);
    if (same) {
      if (!slot->temp.empty()) ::unlink(slot->temp.c_str());
      unregisterTemp(slot->registered);
      return core::makeError(name + ": is named as two outputs of one run");
    }
  }
  slots_.push_back(std::move(slot));
  return {};
}

core::Status OutputSet::write(const fs::path& path, const Writer& writer) {
  if (path.empty()) return {};
  Slot* s = find(path);
  assert(s && "OutputSet::write: claim the output first");
  if (!s) return core::makeError(detail::displayName(path) + ": was not claimed as an output");
  if (s->stream) {
    std::ostringstream os;
    if (auto st = runWriter(writer, os, s->name); !st) return st;
    s->pending = std::move(os).str();
  } else {
    // Written from the start each time (a second write replaces the first).
    if (::ftruncate(s->fd.get(), 0) != 0 || ::lseek(s->fd.get(), 0, SEEK_SET) != 0)
      return core::makeError(s->name + ": cannot write its temporary file: " + std::strerror(errno));
    FdStreambuf buf(s->fd.get());
    std::ostream os(&buf);
    if (auto st = runWriter(writer, os, s->name); !st) return st;
    os.flush();
    if (buf.error() != 0) return core::makeError(s->name + ": writing failed: " + std::strerror(buf.error()));
    if (!os) return core::makeError(s->name + ": writing failed");
  }
  s->written = true;
  return {};
}

core::Status OutputSet::commit() {
  for (const auto& s : slots_)
    if (!s->written) return core::makeError(s->name + ": nothing was written to it");
  for (auto& s : slots_) {
    if (!s->stream) continue;
    if (const int e = writeFully(s->fd.get(), s->pending.data(), s->pending.size()))
      return core::makeError(s->name + ": writing failed: " + std::strerror(e));
  }
  // Closing a file can be where a full disk (or a network file system) reports the write failed.
  for (auto& s : slots_) {
    if (s->stream) continue;
    if (::close(s->fd.release()) != 0) return core::makeError(s->name + ": writing failed: " + std::strerror(errno));
  }
  const SignalsHeld held;  // every output moves into place, or (a signal before this) none
  for (auto& s : slots_) {
    if (s->stream) continue;
    if (::rename(s->temp.c_str(), s->target.c_str()) != 0)
      return core::makeError(s->name + ": cannot move the written file into place: " + std::strerror(errno));
    s->temp.clear();
    unregisterTemp(s->registered);
    s->registered = -1;
  }
  return {};
}

Writer textWriter(std::string text) {
  return [text = std::move(text)](std::ostream& os, const std::string&) -> core::Status {
    os << text;
    return {};
  };
}

core::Status writeAtomically(const fs::path& path, const Writer& writer) {
  if (path.empty()) return core::makeError("no output file name given");
  OutputSet out;
  if (auto s = out.claim(path); !s) return s;
  if (auto s = out.write(path, writer); !s) return s;
  return out.commit();
}

core::Status writeAtomically(const fs::path& path, const std::function<core::Status(std::ostream&)>& write) {
  if (!write) return core::makeError(detail::displayName(path) + ": nothing to write (no write function given)");
  return writeAtomically(path, Writer([&](std::ostream& os, const std::string&) { return write(os); }));
}

core::Status writeTextAtomically(const fs::path& path, const std::string& text) {
  return writeAtomically(path, textWriter(text));
}

}  // namespace arsurf::io
