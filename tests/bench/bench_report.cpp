// Formatting the measurements: per-cloud blocks, the README's Markdown table, and the machine description.
#include "bench_report.h"

#include <sched.h>
#include <sys/utsname.h>

#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

namespace arsurf::bench {

std::string fmt(const char* f, ...) {
  char buf[512];
  va_list args;
  va_start(args, f);
  std::vsnprintf(buf, sizeof buf, f, args);
  va_end(args);
  return buf;
}

namespace {

std::string cpuModel() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
  }
  return "unknown CPU";
}

// The 1-minute load average: other work on the machine inflates and scatters the times, so the report says how
// busy it was.
std::string loadAverage() {
  std::ifstream f("/proc/loadavg");
  std::string one;
  return (f >> one) ? one : "unknown";
}

// The denominator of every ratio: ours with the fast supervoxels when that ran on the cloud (it runs on organized
// clouds only), else ours with VCCS.
const Measurement* oursOf(const CloudResult& r) {
  for (const char* key : {"fast", "ours"})
    for (const auto& m : r.methods)
      if (m.method.key == key && m.measurement.ok()) return &m.measurement;
  return nullptr;
}

bool isReference(const CloudResult& r, const Measurement& m) { return oursOf(r) == &m; }

std::string ratioText(const Measurement& m, const Measurement* ours) {
  if (!ours || ours->totalMs <= 0.0) return "";
  return fmt("%.2f×", m.totalMs / ours->totalMs);
}

std::string stagesText(const Measurement& m, const char* separator, const char* unit) {
  std::string s;
  for (const auto& st : m.stages) s += (s.empty() ? "" : separator) + st.name + fmt(" %.1f", st.ms);
  return s + unit;
}

std::string cloudShape(const Measurement& m) {
  return m.height > 1 ? fmt("%u×%u", m.width, m.height) : fmt("%u points, unorganized", m.width);
}

// Width, height and valid points are the same in every child's report; take them from the first that loaded.
const Measurement* anyLoaded(const CloudResult& r) {
  for (const auto& m : r.methods)
    if (m.measurement.width > 0) return &m.measurement;
  return nullptr;
}

std::string truthText(const CloudResult& r) {
  for (const auto& m : r.methods)
    if (m.measurement.quality) {
      const int n = m.measurement.quality->groundTruthRegions;
      return fmt("ground truth: %d regions%s", n, r.cloud.truth == Truth::Mosd ? " (mOSD parts merged)" : "");
    }
  return "no ground truth";
}

}  // namespace

std::vector<std::string> systemLines() {
  cpu_set_t set;
  CPU_ZERO(&set);
  const int usable = sched_getaffinity(0, sizeof set, &set) == 0 ? CPU_COUNT(&set) : 0;
  utsname u{};
  uname(&u);
#ifdef NDEBUG
  const char* build = "optimized (NDEBUG)";
#else
  const char* build = "NOT optimized (asserts on): times are not representative";
#endif
  return {
      "CPU: " + cpuModel() +
          fmt(", %u logical CPUs (%d usable by this process)", std::thread::hardware_concurrency(), usable) +
          ", load average " + loadAverage() + " when the run started",
      std::string("System: ") + u.sysname + " " + u.release + ", " + "GCC " + __VERSION__ + ", " + pclVersion() +
          ", build " + ARSURF_BENCH_BUILD_TYPE + " " + build,
  };
}

std::vector<std::string> machineLines(int repeats) {
  auto lines = systemLines();
  lines.push_back(
      fmt("Every method single-threaded but \"2 threads\"; median of %d run%s; loading and conversion to the method's "
          "input excluded; each (cloud, method) in its own process for its peak memory.",
          repeats, repeats == 1 ? "" : "s"));
  return lines;
}

void printCloudBlock(std::ostream& out, const CloudResult& r) {
  out << "=== " << r.cloud.name << "  (" << r.cloud.source << ")\n";
  if (!r.skipped.empty()) {
    out << "    skipped: " << r.skipped << "\n\n";
    return;
  }
  if (const Measurement* any = anyLoaded(r))
    out << "    " << cloudShape(*any) << ", " << any->validPoints << " valid points, " << truthText(r) << "\n";
  const Measurement* ours = oursOf(r);
  for (const auto& [method, m] : r.methods) {
    out << fmt("  %-22s", method.label.c_str());
    if (!m.ok()) {
      out << "not run: " << m.error << "\n";
      continue;
    }
    out << stagesText(m, " | ", " ms") << "\n";
    out << fmt("  %-22s", "")
        << fmt("total %.1f ms (runs %.1f–%.1f ms)", m.totalMs, m.fastestMs, m.slowestMs);
    if (!isReference(r, m) && ours) out << "  = " << ratioText(m, ours) << " ours";
    out << "\n";
    out << fmt("  %-22s", "")
        << fmt("peak %.1f MB, %.1f MB above the loaded cloud%s", m.peakMb, m.peakAboveCloudMb(),
               m.peakIncludesLoading ? " (includes loading: peak reset failed)" : "")
        << "\n";
    out << fmt("  %-22s", "") << m.segments << " segments";
    if (!m.note.empty()) out << " (" << m.note << ")";
    if (m.quality) {
      const Quality& q = *m.quality;
      out << fmt("; Hoover correct %d/%d (T=0.8), IoU F1 %.3f (IoU>=0.75)", q.correct, q.groundTruthRegions, q.f1);
      if (q.tableIou) out << fmt(", table IoU %.3f", *q.tableIou);
    }
    out << "\n";
  }
  if (ours) {
    // The line the README quotes: each PCL method's time against ours.
    for (const auto& [method, m] : r.methods)
      if (!isReference(r, m) && m.ok())
        out << fmt("    %s %.1f ms = %s ours (%.1f ms)\n", method.label.c_str(), m.totalMs, ratioText(m, ours).c_str(),
                   ours->totalMs);
  }
  out << "\n";
}

std::string markdownTable(const std::vector<CloudResult>& results, const std::vector<std::string>& machine) {
  std::ostringstream md;
  for (const auto& line : machine) md << line << "  \n";
  md << "\n| Cloud | Method | Stages (median ms) | Total (ms) | × ours | Peak MB | Above cloud MB | Segments "
        "| Hoover correct (T=0.8) | IoU F1 (≥0.75) | Table IoU |\n";
  md << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : results) {
    if (!r.skipped.empty()) continue;
    const Measurement* any = anyLoaded(r);
    const std::string cloud = r.cloud.name + (any ? " (" + cloudShape(*any) + ")" : "");
    const Measurement* ours = oursOf(r);
    for (const auto& [method, m] : r.methods) {
      if (!m.ok()) {
        md << "| " << cloud << " | " << method.label << " | not run: " << m.error << " | | | | | | | | |\n";
        continue;
      }
      const std::string ratio = isReference(r, m) ? "1×" : ratioText(m, ours);
      std::string hoover = "–", f1 = "–", table = "–";
      if (m.quality) {
        hoover = fmt("%d/%d", m.quality->correct, m.quality->groundTruthRegions);
        f1 = fmt("%.2f", m.quality->f1);
        if (m.quality->tableIou) table = fmt("%.2f", *m.quality->tableIou);
      }
      md << "| " << cloud << " | " << method.label << " | " << stagesText(m, " + ", "") << " | "
         << fmt("%.1f", m.totalMs) << " | " << (ratio.empty() ? "–" : ratio) << " | " << fmt("%.0f", m.peakMb)
         << " | " << fmt("%.0f", m.peakAboveCloudMb()) << " | " << m.segments << " | " << hoover << " | " << f1 << " | "
         << table << " |\n";
    }
  }
  md << "\nTimes: wall clock, median over the runs; \"× ours\" = the method's total / ours' total on the same "
        "cloud (ours with the fast supervoxels where they ran, else with VCCS). Peak MB: ru_maxrss of the process running the method (its high-water mark reset once the cloud "
        "was loaded); above cloud = peak − VmRSS after loading. Quality against the per-point ground truth "
        "(built-in scenes: surfaces; mOSD: objects, parts merged, so a surface detector splitting a box into "
        "faces over-segments it): Hoover correct detections / ground-truth regions, IoU-matched F1, and the "
        "best IoU with mOSD's table (labels 1–9).\n";
  return md.str();
}

}  // namespace arsurf::bench
