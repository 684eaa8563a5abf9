// Running the built arsurf executable as a user runs it, for the command-line tests, and what they look at after: its exit code, what it printed,
// how long it took and its peak memory, with a time limit so that a hang fails the test instead of stopping it.
#pragma once

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace arsurf::test {

struct CliRun {
  int exitCode = -1;       // -1: killed by a signal (see signal) or by the time limit
  int signal = 0;          // the signal that ended it, if one did
  bool timedOut = false;   // killed because it ran past RunOptions::timeoutSeconds
  std::string out;         // stdout
  std::string err;         // stderr
  double seconds = 0.0;    // wall-clock time
  double peakMb = 0.0;     // peak resident memory (the child's ru_maxrss)
};

struct RunOptions {
  std::string program;              // what runs; empty: the arsurf executable (ARSURF_CLI_PATH)
  std::vector<std::string> asUser;  // a command and its arguments that run it as another user (setpriv's)
  std::filesystem::path cwd;        // the working directory (default: the test's)
  double timeoutSeconds = 300.0;
  std::string stdinFile = "/dev/null";
};

// ---- what the command-line tests look at -------------------------------------------------------------------------

inline std::string readAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

inline std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Every entry of a folder, hidden ones included (a left-over temporary file is ".arsurf-XXXXXX").
inline std::set<std::string> listFolder(const std::filesystem::path& dir) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// ---- running the executable ---------------------------------------------------------------------------------

// A started run: its process, and where its stdout and stderr go.
struct Spawned {
  pid_t pid = -1;
  std::filesystem::path outFile, errFile;
  std::chrono::steady_clock::time_point started;
};

// Starts ARSURF_CLI_PATH with `args`, without a display whatever the caller's environment (these are tests of the
// command line, not of the window). stdout and stderr go to files in `logDir`, which must not be a folder whose
// contents a test inspects.
inline Spawned spawnArsurf(const std::vector<std::string>& args, const std::filesystem::path& logDir,
                           const RunOptions& options = {}) {
  static int counter = 0;
  std::filesystem::create_directories(logDir);
  Spawned s;
  s.outFile = logDir / ("run" + std::to_string(counter) + ".out");
  s.errFile = logDir / ("run" + std::to_string(counter) + ".err");
  ++counter;
  std::vector<std::string> argv = options.asUser;
  argv.push_back(options.program.empty() ? std::string(ARSURF_CLI_PATH) : options.program);
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (auto& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  s.started = std::chrono::steady_clock::now();
  s.pid = ::fork();
  if (s.pid == 0) {
    if (!options.cwd.empty() && ::chdir(options.cwd.c_str()) != 0) ::_exit(126);
    const int in = ::open(options.stdinFile.c_str(), O_RDONLY);
    const int out = ::open(s.outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(s.errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, 0), ::dup2(out, 1), ::dup2(err, 2);
    // As from a terminal: the signals that end a run at their defaults and unblocked, whatever the test runner
    // inherited (a shell's background job ignores SIGINT, and arsurf rightly leaves an ignored signal ignored).
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::unsetenv("DISPLAY");
    ::unsetenv("WAYLAND_DISPLAY");
    ::execvp(cargs[0], cargs.data());
    ::_exit(127);
  }
  return s;
}

// Waits for a started run, killing it past `timeoutSeconds`.
inline CliRun waitArsurf(const Spawned& s, double timeoutSeconds = 300.0) {
  CliRun r;
  if (s.pid < 0) return r;
  int status = 0;
  rusage usage{};
  for (;;) {
    if (::wait4(s.pid, &status, WNOHANG, &usage) == s.pid) break;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
    if (r.seconds > timeoutSeconds && !r.timedOut) {
      r.timedOut = true;
      ::kill(s.pid, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - s.started).count();
  r.peakMb = double(usage.ru_maxrss) / 1024.0;
  if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readAll(s.outFile);
  r.err = readAll(s.errFile);
  return r;
}

// Runs ARSURF_CLI_PATH with `args` to its end (spawnArsurf, then waitArsurf).
inline CliRun runArsurf(const std::vector<std::string>& args, const std::filesystem::path& logDir,
                        const RunOptions& options = {}) {
  return waitArsurf(spawnArsurf(args, logDir, options), options.timeoutSeconds);
}

}  // namespace arsurf::test
