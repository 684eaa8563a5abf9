// allocatableBytes and checkAllocation: what the machine can give, asked before an allocation an input sized.
#include "arsurf/core/limits.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>

namespace arsurf::core {

namespace {

constexpr std::uint64_t kUnlimited = std::numeric_limits<std::uint64_t>::max();

// MemAvailable from /proc/meminfo (the kernel's estimate of what can be allocated without swapping), in bytes.
std::uint64_t memAvailable() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb) {
    std::getline(in, unit);
    if (key == "MemAvailable:") return kb * 1024;
  }
  return kUnlimited;
}

std::uint64_t addressSpaceLeft() {
  rlimit lim{};
  if (getrlimit(RLIMIT_AS, &lim) != 0 || lim.rlim_cur == RLIM_INFINITY) return kUnlimited;
  // What the process already maps (VmSize) is used up from the limit.
  std::ifstream in("/proc/self/status");
  std::uint64_t used = 0;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmSize:", 0) == 0) used = std::stoull(line.substr(7)) * 1024;
  const std::uint64_t limit = lim.rlim_cur;
  return used < limit ? limit - used : 0;
}

}  // namespace

std::uint64_t allocatableBytes() { return std::min(memAvailable(), addressSpaceLeft()); }

std::string formatBytes(std::uint64_t bytes) {
  char buf[48];
  const double mb = double(bytes) / (1024.0 * 1024.0);
  if (mb >= 1024.0)
    std::snprintf(buf, sizeof buf, "%.1f GB", mb / 1024.0);
  else
    std::snprintf(buf, sizeof buf, "%.0f MB", mb < 1.0 && bytes > 0 ? 1.0 : mb);
  return buf;
}

Status checkAllocation(std::uint64_t bytes, const std::string& what) {
  const std::uint64_t can = allocatableBytes();
  if (bytes <= can) return {};
  return makeError(what + " needs " + formatBytes(bytes) + ", more than the " + formatBytes(can) +
                   " this machine can give now");
}

}  // namespace arsurf::core
