// Sequences: opening a folder of frames (by what it holds) and recording one.
#include "arsurf/io/sequence.h"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <locale>
#include <sstream>

#include "arsurf/core/parse.h"
#include "file_access.h"
#include "intrinsics_file.h"

namespace arsurf::io {

namespace fs = std::filesystem;

namespace {

constexpr double kMaxFps = 1000.0;
// An association file: 64 MB holds a million lines, some 15 hours of frames at 30 fps.
constexpr std::uint64_t kMaxListBytes = std::uint64_t{64} << 20;

// Days since 1970-01-01 of a proleptic Gregorian date (H. Hinnant's days_from_civil).
long long daysFromCivil(int y, unsigned m, unsigned d) {
  y -= m <= 2 ? 1 : 0;
  const long long era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

void civilFromDays(long long z, int& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<int>(static_cast<long long>(yoe) + era * 400 + (m <= 2 ? 1 : 0));
}

bool digits(const std::string& s, std::size_t at, std::size_t n) {
  if (at + n > s.size()) return false;
  for (std::size_t i = at; i < at + n; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

int number(const std::string& s, std::size_t at, std::size_t n) { return std::stoi(s.substr(at, n)); }

std::vector<fs::path> filesIn(const fs::path& folder, const std::function<bool(const fs::path&)>& keep) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    std::error_code fec;
    if (e.is_regular_file(fec) && keep(e.path())) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end(), [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  return out;
}

bool isDepthImage(const fs::path& p) {
  const std::string ext = detail::lowerExtension(p);
  const std::string stem = p.stem().string();
  return (ext == ".png" || ext == ".tif" || ext == ".tiff" || ext == ".pgm") && stem.size() > 6 &&
         stem.compare(stem.size() - 6, 6, "_depth") == 0;
}

// Times from the frames' names when every one carries a stamp and they do not decrease, else at `fps`.
bool timesFromNames(std::vector<Sequence::Frame>& frames, double fps) {
  std::vector<double> stamps;
  for (const auto& f : frames) stamps.push_back(stampSeconds(f.name));
  const bool stamped = std::all_of(stamps.begin(), stamps.end(), [](double s) { return s >= 0.0; }) &&
                       std::is_sorted(stamps.begin(), stamps.end());
  for (std::size_t k = 0; k < frames.size(); ++k)
    frames[k].time = stamped ? stamps[k] - stamps[0] : double(k) / fps;
  return stamped;
}

// The folder's intrinsics file: the first *.json / *.xml (in name order) that reads as one; nullopt when none does.
std::optional<detail::IntrinsicsFile> folderIntrinsics(const fs::path& folder) {
  for (const auto& p : filesIn(folder, [](const fs::path& f) {
         const std::string e = detail::lowerExtension(f);
         return e == ".json" || e == ".xml";
       })) {
    auto inside = detail::confinedPath(folder, p.filename().string(), detail::displayName(folder));
    if (!inside) continue;
    auto k = detail::readIntrinsicsFile(inside.value());
    if (k) return k.value();
  }
  return std::nullopt;
}

// An association file's frames: (depth, colour) per line, each a file of the folder. The names are checked when
// the list is read (an absolute path or a ".." is an error naming its line) and resolved when the frame is loaded
// (a link out of the folder, or a file that is missing, makes that frame unreadable).
core::Result<Sequence> associated(const fs::path& folder, const fs::path& file, const std::string& name,
                                  const RgbdOptions& rgbd, double fps) {
  const bool redwood = file.filename() == "rgbd.match";
  auto text = detail::readWholeFile(file, kMaxListBytes);
  if (!text) return text.error();
  std::istringstream in(text.value());
  struct Pair {
    std::string depth, color;
  };
  std::vector<Pair> pairs;
  std::vector<Sequence::Frame> frames;
  std::string line;
  int lineNo = 0;
  bool timed = !redwood;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    ls.imbue(std::locale::classic());
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    const std::string where = detail::displayName(file) + ": line " + std::to_string(lineNo);
    Pair p;
    double t = double(frames.size()) / fps;
    if (redwood) {
      if (tok.size() != 2) return core::makeError(where + ": expected 'DEPTH COLOUR', got " + core::quoted(line));
      p = {tok[0], tok[1]};
    } else {
      if (tok.size() != 4)
        return core::makeError(where + ": expected 'TIME COLOUR TIME DEPTH', got " + core::quoted(line));
      char* end = nullptr;
      t = std::strtod(tok[2].c_str(), &end);
      if (end == tok[2].c_str() || *end != '\0' || !std::isfinite(t))
        return core::makeError(where + ": the depth time " + core::quoted(tok[2]) + " is not a number");
      p = {tok[3], tok[1]};
    }
    for (const std::string& n : {p.depth, p.color})
      if (auto st = detail::checkConfinedName(n, where); !st) return st.error();
    frames.push_back({p.depth, t});
    pairs.push_back(std::move(p));
  }
  if (frames.empty()) return core::makeError(detail::displayName(file) + ": lists no frames");
  if (timed) {
    for (std::size_t k = 1; k < frames.size(); ++k)
      if (frames[k].time < frames[k - 1].time)
        return core::makeError(detail::displayName(file) + ": the times go backwards at " + frames[k].name);
    const double t0 = frames[0].time;
    for (auto& f : frames) f.time -= t0;
  }
  RgbdOptions options = rgbd;
  if (!options.intrinsics && !options.intrinsicsFile) {
    if (auto k = folderIntrinsics(folder)) {
      options.intrinsics = k->intrinsics;
      if (!options.depthScale && k->depthScale) options.depthScale = k->depthScale;
    }
  }
  auto load = [pairs, options, name, folder](std::size_t k) -> core::Result<core::Cloud> {
    auto depth = detail::confinedPath(folder, pairs.at(k).depth, name);
    if (!depth) return depth.error();
    auto color = detail::confinedPath(folder, pairs.at(k).color, name);
    if (!color) return color.error();
    RgbdOptions o = options;
    o.color = color.value();
    return readRgbd(depth.value(), o);  // the reader's message names the file, folder and all
  };
  return Sequence(name, std::move(frames), std::move(load), timed, fps);
}

}  // namespace

core::Result<core::Cloud> Sequence::load(std::size_t k) const {
  // A frame too large for this machine, or a library's exception, is that frame's error, never the stream's end.
  try {
    return load_(k);
  } catch (const std::bad_alloc&) {
    return core::makeError(name_ + ": " + frames_.at(k).name + ": out of memory while loading the frame");
  } catch (const std::exception& e) {
    return core::makeError(name_ + ": " + frames_.at(k).name + ": " + e.what());
  }
}

Sequence::Sequence(std::string name, std::vector<Frame> frames, Loader load, bool timed, double nominalFps)
    : name_(std::move(name)), frames_(std::move(frames)), load_(std::move(load)), timed_(timed), nominalFps_(nominalFps) {
  assert(!frames_.empty() && "a sequence holds at least one frame");
}

double Sequence::frameRate() const {
  const double span = frames_.back().time - frames_.front().time;
  if (!timed_ || frames_.size() < 2 || !(span > 0.0)) return nominalFps_;
  return std::min(kMaxFps, double(frames_.size() - 1) / span);
}

double stampSeconds(const std::string& name) {
  for (std::size_t i = 0; i + 15 <= name.size(); ++i) {
    if (!digits(name, i, 8) || name[i + 8] != 'T' || !digits(name, i + 9, 6)) continue;
    if (i > 0 && name[i - 1] >= '0' && name[i - 1] <= '9') continue;
    const int y = number(name, i, 4), mo = number(name, i + 4, 2), d = number(name, i + 6, 2);
    const int h = number(name, i + 9, 2), mi = number(name, i + 11, 2), s = number(name, i + 13, 2);
    if (mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s > 60) continue;
    double fraction = 0.0;
    std::size_t j = i + 15;
    if (j < name.size() && name[j] == '.') {
      double scale = 0.1;
      for (++j; j < name.size() && name[j] >= '0' && name[j] <= '9'; ++j, scale *= 0.1)
        fraction += (name[j] - '0') * scale;
    }
    return double(daysFromCivil(y, unsigned(mo), unsigned(d))) * 86400.0 + h * 3600.0 + mi * 60.0 + s + fraction;
  }
  return -1.0;
}

std::string formatStamp(double seconds) {
  const long long micros = std::llround(seconds * 1e6);
  const long long secs = micros / 1000000, frac = micros % 1000000;
  const long long days = secs / 86400, rest = secs % 86400;
  int y = 0;
  unsigned m = 0, d = 0;
  civilFromDays(days, y, m, d);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%04d%02u%02uT%02lld%02lld%02lld.%06lld", y, m, d, rest / 3600, rest / 60 % 60,
                rest % 60, frac);
  return buf;
}

core::Result<Sequence> openSequence(const fs::path& folder, const RgbdOptions& rgbd, double fps) {
  const std::string name = detail::displayName(folder);
  if (!(std::isfinite(fps) && fps > 0.0 && fps <= kMaxFps))
    return core::makeError(name + ": the frame rate must be in (0, 1000] frames per second (got " +
                           std::to_string(fps) + ")");
  std::error_code ec;
  if (!fs::exists(folder, ec)) return core::makeError(name + ": no such folder");
  if (!fs::is_directory(folder, ec)) return core::makeError(name + ": is not a folder of frames");

  for (const char* assoc : {"rgbd.match", "associations.txt", "associate.txt"})
    if (fs::is_regular_file(folder / assoc, ec)) return associated(folder, folder / assoc, name, rgbd, fps);

  const auto clouds = filesIn(folder, [](const fs::path& p) {
    const std::string e = detail::lowerExtension(p);
    return e == ".pcd" || e == ".ply";
  });
  const auto depths = clouds.empty() ? filesIn(folder, isDepthImage) : std::vector<fs::path>{};
  const auto& files = clouds.empty() ? depths : clouds;
  if (files.empty())
    return core::makeError(name + ": no frames (expected *.pcd or *.ply files, NAME_depth.png/.tiff images, or an "
                                  "association file: rgbd.match, associations.txt)");
  std::vector<Sequence::Frame> frames;
  for (const auto& f : files) frames.push_back({f.filename().string(), 0.0});
  const bool timed = timesFromNames(frames, fps);

  Sequence::Loader load;
  if (!clouds.empty()) {
    std::optional<core::Intrinsics> k;
    if (fs::exists(fs::symlink_status(folder / "intrinsics.json", ec))) {
      auto path = detail::confinedPath(folder, "intrinsics.json", name);
      if (!path) return path.error();
      auto file = detail::readIntrinsicsFile(path.value());
      if (!file) return core::makeError(name + ": " + file.error().message);
      k = file->intrinsics;
    }
    load = [files, k, name, folder](std::size_t i) -> core::Result<core::Cloud> {
      auto path = detail::confinedPath(folder, files.at(i).filename().string(), name);
      if (!path) return path.error();
      auto c = readCloud(path.value());
      if (c && k && c->organized() && !c->intrinsics) c->intrinsics = k;
      return c;
    };
  } else {
    load = [files, rgbd, name, folder](std::size_t i) -> core::Result<core::Cloud> {
      auto path = detail::confinedPath(folder, files.at(i).filename().string(), name);
      if (!path) return path.error();
      return readRgbd(path.value(), rgbd);
    };
  }
  return Sequence(name, std::move(frames), std::move(load), timed, fps);
}

core::Result<SequenceRecorder> SequenceRecorder::create(const fs::path& folder) {
  const std::string name = detail::displayName(folder);
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    return core::makeError(name + ": is a file, not a folder to record into");
  if (!fs::exists(folder, ec) && !fs::create_directories(folder, ec))
    return core::makeError(name + ": cannot create the folder (" + ec.message() + ")");
  const auto held = filesIn(folder, [](const fs::path& p) {
    const std::string e = detail::lowerExtension(p);
    return e == ".pcd" || e == ".ply" || isDepthImage(p);
  });
  if (!held.empty())
    return core::makeError(name + ": already holds frames (" + held.front().filename().string() +
                           "…); record into an empty folder");
  SequenceRecorder r;
  r.folder_ = folder;
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  r.startSeconds_ = std::chrono::duration<double>(now).count();
  return r;
}

core::Status SequenceRecorder::write(const core::Cloud& cloud, double time) {
  if (written_ > 0 && time < lastTime_)
    return core::makeError(detail::displayName(folder_) + ": frame times must not go backwards");
  if (!wroteIntrinsics_ && cloud.intrinsics && cloud.organized()) {
    const core::Intrinsics& k = *cloud.intrinsics;
    std::ostringstream json;
    json.imbue(std::locale::classic());
    json.precision(17);
    json << "{\n  \"width\" : " << cloud.width << ",\n  \"height\" : " << cloud.height
         << ",\n  \"intrinsic_matrix\" : [ " << k.fx << ", 0, 0, 0, " << k.fy << ", 0, " << k.cx << ", " << k.cy
         << ", 1 ]\n}\n";
    if (auto s = writeTextAtomically(folder_ / "intrinsics.json", json.str()); !s) return s;
    wroteIntrinsics_ = true;
  }
  // Microsecond stamps: two frames less than 1 µs apart would share a name, so the later one is moved on by 1 µs.
  const double at = std::max(time, written_ > 0 ? lastTime_ + 1e-6 : time);
  auto s = writeCloudPcd(folder_ / ("frame_" + formatStamp(startSeconds_ + at) + ".pcd"), cloud);
  if (!s) return s;
  lastTime_ = at;
  ++written_;
  return {};
}

}  // namespace arsurf::io
