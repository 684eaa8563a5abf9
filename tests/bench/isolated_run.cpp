// The child process of a measurement (load, prepare, run R times, score) and its report to the parent by a pipe.
#include "isolated_run.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "arsurf/core/clock.h"
#include "arsurf/eval/metrics.h"

namespace arsurf::bench {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// VmRSS of this process in kB (Linux /proc), 0 when unreadable.
long residentKb() {
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return 0;
}

// Resets the kernel's RSS high-water mark to the current RSS (Linux >= 4.0, "5" in proc(5) clear_refs). Without
// it ru_maxrss would keep the loader's peak (a PCD decompressed into temporary buffers, a ray-cast scene), which
// can exceed the method's own peak and hide it.
bool resetPeakRss() {
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return static_cast<bool>(f);
}

long peakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;  // kB on Linux
}

// The child's report: "key<TAB>value" lines, values without tabs or newlines.
class Report {
 public:
  void put(const std::string& key, const std::string& value) {
    std::string v = value;
    std::replace_if(
        v.begin(), v.end(), [](char c) { return c == '\t' || c == '\n' || c == '\r'; }, ' ');
    out_ << key << '\t' << v << '\n';
  }
  void put(const std::string& key, double value) {
    std::ostringstream s;
    s.precision(17);
    s << value;
    put(key, s.str());
  }
  std::string text() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

void measureHere(const CloudSpec& spec, const MethodInfo& info, int repeats, Report& r) {
  auto cloud = loadCloud(spec);
  if (!cloud) return r.put("error", cloud.error().message);
  r.put("width", cloud->width);
  r.put("height", cloud->height);
  r.put("valid", static_cast<double>(cloud->validCount()));
  auto method = makeMethod(info.key);
  if (!method) return r.put("error", "unknown method '" + info.key + "'");
  if (auto s = method->prepare(cloud.value()); !s) return r.put("error", s.error().message);

  r.put("loaded_kb", static_cast<double>(residentKb()));
  if (!resetPeakRss()) r.put("peak_includes_loading", 1.0);

  std::map<std::string, std::vector<double>> stageMs;
  std::vector<std::string> order;
  std::vector<double> totals;
  MethodRun last;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto run = method->run();
    totals.push_back(core::msSince(t0));
    if (!run) return r.put("error", run.error().message);
    for (const auto& s : run->stages) {
      if (!stageMs.count(s.name)) order.push_back(s.name);
      stageMs[s.name].push_back(s.ms);
    }
    last = std::move(run).value();
  }
  // Before scoring, whose allocations are not the method's.
  r.put("peak_kb", static_cast<double>(peakRssKb()));
  r.put("repeats", repeats);
  for (const auto& name : order) r.put("stage", name + " " + std::to_string(median(stageMs[name])));
  r.put("total_ms", median(totals));
  r.put("fastest_ms", *std::min_element(totals.begin(), totals.end()));
  r.put("slowest_ms", *std::max_element(totals.begin(), totals.end()));
  r.put("segments", last.segments);
  const std::string after = method->afterRuns();
  r.put("note", last.note + (after.empty() ? "" : "; " + after));

  const auto truth = groundTruth(spec, cloud.value());
  if (truth.empty() || truth.size() != last.labels.size()) return;
  const eval::EvalReport e = eval::evaluate(truth, last.labels, eval::EvalOptions{0.8, 0.75, 0});
  r.put("gt_regions", e.hoover.groundTruthRegions);
  r.put("machine_regions", e.hoover.machineRegions);
  r.put("correct", e.hoover.correct);
  r.put("f1", e.match.f1);
  if (spec.truth == Truth::Mosd) {
    // mergeMosdParts maps the table's parts 1–9 to label 1.
    for (const auto& g : e.regions)
      if (g.label == 1) r.put("table_iou", g.bestIou);
  }
}

Measurement parse(const std::string& text) {
  // Every key once, except "stage", which repeats in the method's order.
  std::map<std::string, std::string> kv;
  Measurement m;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const std::string key = line.substr(0, tab), value = line.substr(tab + 1);
    if (key == "stage") {
      const auto sp = value.rfind(' ');
      m.stages.push_back({value.substr(0, sp), std::stod(value.substr(sp + 1))});
    } else {
      kv[key] = value;
    }
  }
  const auto num = [&](const char* key) { return kv.count(key) ? std::stod(kv[key]) : 0.0; };
  m.error = kv["error"];
  m.note = kv["note"];
  m.width = static_cast<std::uint32_t>(num("width"));
  m.height = static_cast<std::uint32_t>(num("height"));
  m.validPoints = static_cast<std::uint64_t>(num("valid"));
  m.loadedMb = num("loaded_kb") / 1024.0;
  m.peakMb = num("peak_kb") / 1024.0;
  m.peakIncludesLoading = kv.count("peak_includes_loading") > 0;
  m.repeats = static_cast<int>(num("repeats"));
  m.totalMs = num("total_ms");
  m.fastestMs = num("fastest_ms");
  m.slowestMs = num("slowest_ms");
  m.segments = static_cast<std::uint32_t>(num("segments"));
  if (kv.count("gt_regions")) {
    Quality q;
    q.groundTruthRegions = static_cast<int>(num("gt_regions"));
    q.machineRegions = static_cast<int>(num("machine_regions"));
    q.correct = static_cast<int>(num("correct"));
    q.f1 = num("f1");
    if (kv.count("table_iou")) q.tableIou = num("table_iou");
    m.quality = q;
  }
  return m;
}

}  // namespace

Measurement measureIsolated(const CloudSpec& cloud, const MethodInfo& method, int repeats) {
  int fds[2];
  Measurement failed;
  if (pipe(fds) != 0) {
    failed.error = std::string("pipe() failed: ") + std::strerror(errno);
    return failed;
  }
  // Anything still buffered would be written twice, once by each process.
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    failed.error = std::string("fork() failed: ") + std::strerror(errno);
    return failed;
  }
  if (pid == 0) {
    close(fds[0]);
    Report r;
    try {
      measureHere(cloud, method, repeats, r);
    } catch (const std::exception& e) {
      r.put("error", std::string("exception: ") + e.what());
    }
    const std::string text = r.text();
    for (std::size_t done = 0; done < text.size();) {
      const ssize_t n = write(fds[1], text.data() + done, text.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    // _exit: the parent's atexit handlers and static destructors are not the child's to run.
    _exit(0);
  }

  close(fds[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fds[0], buf, sizeof buf);
    if (n > 0)
      text.append(buf, static_cast<std::size_t>(n));
    else if (n < 0 && errno == EINTR)
      continue;
    else
      break;
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }

  Measurement m = parse(text);
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    m.error = "crashed: signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  } else if (m.error.empty() && m.repeats == 0) {
    m.error = "the child process reported nothing (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  }
  return m;
}

}  // namespace arsurf::bench
