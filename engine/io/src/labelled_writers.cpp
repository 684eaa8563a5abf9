// The labelled PLY and PCD (a cloud with the detector's label and curvature per point) and the plain PCD of
// recordings, as Writers for an OutputSet and as single atomic writes.
#include <bit>
#include <cstring>
#include <limits>
#include <locale>
#include <sstream>
#include <string>

#include "arsurf/io/cloud_io.h"
#include "arsurf/io/sequence.h"
#include "file_access.h"

// Both formats are written by hand rather than through PCL's writers: each is a short text header and a packed
// array, and PCL's writers open files by name themselves, which would bypass OutputSet's temporary file and
// rename (the guarantee that a failed write leaves the previous file intact).
namespace arsurf::io {

namespace {

// Grey for points without colour in the PLY output (which always has red/green/blue).
constexpr std::uint8_t kNoColorGrey = 128;

// Appends `v` little-endian (both formats are written little-endian, PCD by PCL's convention on x86 and ARM).
template <class T>
void putLe(std::string& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(b), sizeof(T));
}

core::Status checkSizes(const std::string& name, const core::Cloud& cloud, const core::Segmentation& seg) {
  const std::string n = std::to_string(cloud.size());
  if (seg.labels.size() != cloud.size())
    return core::makeError(name + ": the segmentation has " + std::to_string(seg.labels.size()) +
                           " labels but the cloud has " + n + " points");
  if (seg.curvature.size() != cloud.size())
    return core::makeError(name + ": the segmentation has " + std::to_string(seg.curvature.size()) +
                           " curvatures but the cloud has " + n + " points");
  if (cloud.hasColors() && cloud.colors.size() != cloud.size())
    return core::makeError(name + ": the cloud has " + std::to_string(cloud.colors.size()) + " colours for " + n +
                           " points");
  return {};
}

// The output built a megabyte at a time and handed to the stream, so that a large cloud is never held twice.
struct Chunks {
  explicit Chunks(std::ostream& stream) : os(stream) {}
  void pass() {
    if (bytes.size() < (1u << 20)) return;
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.clear();
  }
  core::Status finish(const std::string& name) {
    os.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!os) return core::makeError(name + ": writing failed");
    return {};
  }
  std::ostream& os;
  std::string bytes;
};

// Both writers keep the input's normals: when it has one for every point.
bool writesNormals(const core::Cloud& cloud) { return !cloud.normals.empty() && cloud.normals.size() == cloud.size(); }

}  // namespace

Writer labelledPly(const core::Cloud& cloud, const core::Segmentation& seg) {
  return [&cloud, &seg](std::ostream& os, const std::string& name) -> core::Status {
    if (auto s = checkSizes(name, cloud, seg); !s) return s;
    const std::size_t valid = cloud.validCount();
    std::ostringstream header;
    header.imbue(std::locale::classic());
    header << "ply\nformat binary_little_endian 1.0\ncomment written by arsurf: label 0 = no surface\n";
    // An organized cloud's grid, which the valid points alone no longer show: a comment that arsurf reads back
    // (readCloud puts the points back on it) and other readers skip. Intrinsics to the last bit of their double.
    if (cloud.organized() && cloud.intrinsics) {
      const core::Intrinsics& k = *cloud.intrinsics;
      header.precision(std::numeric_limits<double>::max_digits10);
      header << "comment arsurf camera " << cloud.width << ' ' << cloud.height << ' ' << k.fx << ' ' << k.fy << ' '
             << k.cx << ' ' << k.cy << "\n";
    }
    // The label twice: as `label` (uint) for PCL's and Open3D's readers, and as `scalar_label` (float, exact below
    // 2^24) with the curvature as `scalar_curvature_per_m`, which CloudCompare loads as scalar fields ("label",
    // "curvature_per_m"); it skips properties not named scalar_*. The input's normals stay (nx ny nz). See
    // docs/formats.md, "PLY".
    const bool normals = writesNormals(cloud);
    header << "element vertex " << valid
           << "\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar red\nproperty uchar green\nproperty uchar blue\n"
           << (normals ? "property float nx\nproperty float ny\nproperty float nz\n" : "")
           << "property uint label\nproperty float scalar_label\nproperty float scalar_curvature_per_m\n"
              "end_header\n";
    Chunks out(os);
    out.bytes = header.str();
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      if (!cloud.isValid(i)) continue;
      const Eigen::Vector3f& p = cloud.positions[i];
      putLe(out.bytes, p.x());
      putLe(out.bytes, p.y());
      putLe(out.bytes, p.z());
      const core::Rgb c = cloud.hasColors() ? cloud.colors[i] : core::Rgb{kNoColorGrey, kNoColorGrey, kNoColorGrey};
      out.bytes.push_back(static_cast<char>(c.r));
      out.bytes.push_back(static_cast<char>(c.g));
      out.bytes.push_back(static_cast<char>(c.b));
      if (normals)
        for (int k = 0; k < 3; ++k) putLe(out.bytes, cloud.normals[i][k]);
      putLe(out.bytes, seg.labels[i]);
      putLe(out.bytes, static_cast<float>(seg.labels[i]));
      putLe(out.bytes, seg.curvature[i]);
      out.pass();
    }
    return out.finish(name);
  };
}

namespace {

// A binary PCD of `cloud` (organized layout and missing points kept): x y z [rgb], with `seg`'s label and curvature
// per point when it is given.
core::Status writePcd(std::ostream& os, const std::string& name, const core::Cloud& cloud,
                      const core::Segmentation* seg) {
  if (seg) {
    if (auto s = checkSizes(name, cloud, *seg); !s) return s;
  } else if (cloud.hasColors() && cloud.colors.size() != cloud.size()) {
    return core::makeError(name + ": the cloud has " + std::to_string(cloud.colors.size()) + " colours for " +
                           std::to_string(cloud.size()) + " points");
  }
  std::uint64_t width = cloud.width, height = cloud.height;
  if (!cloud.organized()) {
    width = cloud.size();
    height = 1;
  } else if (width * height != cloud.size()) {
    return core::makeError(name + ": the cloud is " + std::to_string(width) + "x" + std::to_string(height) +
                           " but holds " + std::to_string(cloud.size()) + " points");
  }
  const bool rgb = cloud.hasColors();
  const Eigen::Vector3f vp = cloud.viewpoint.value_or(Eigen::Vector3f::Zero());
  std::string fields = "x y z", sizes = "4 4 4", types = "F F F", counts = "1 1 1";
  const auto field = [&](const char* f, const char* type) {
    fields += std::string(" ") + f, sizes += " 4", types += std::string(" ") + type, counts += " 1";
  };
  // The input's normals stay, under PCL's names. arsurf's curvature is in 1/m, so it is not PCL's `curvature` (a
  // surface variation, no unit): it has a name of its own (docs/formats.md, "PCD").
  const bool normals = writesNormals(cloud);
  // rgb as PCL stores it: the packed 0x00RRGGBB bits under TYPE F (PCL's tools take a TYPE U rgb for something
  // else: pcl_pcd2ply then writes four bytes under three declared).
  if (rgb) field("rgb", "F");
  if (normals) field("normal_x", "F"), field("normal_y", "F"), field("normal_z", "F");
  if (seg) field("label", "U"), field("curvature_per_m", "F");
  // The input's other fields follow, as they were (core::ExtraField): its labels (ground truth, say) under
  // `input_label` beside arsurf's own, and every field it had that arsurf does not read, under its own name, or
  // with `input_` before it where arsurf writes that name itself. One whose size does not match the cloud's (an
  // augmented cloud's) is not written.
  const bool inputLabels = cloud.hasLabels() && cloud.labels.size() == cloud.size();
  if (inputLabels) field(seg ? "input_label" : "label", "U");
  std::vector<const core::ExtraField*> extras;
  for (const core::ExtraField& e : cloud.extras) {
    if (e.bytes.size() != cloud.size() * e.pointBytes()) continue;
    bool mine = false;
    for (const char* written : {"x", "y", "z", "rgb", "normal_x", "normal_y", "normal_z", "label", "curvature_per_m",
                                "input_label"})
      mine = mine || e.name == written;
    fields.append(mine ? " input_" : " ").append(e.name);
    sizes.append(" ").append(std::to_string(e.size));
    types.push_back(' ');
    types.push_back(e.type);
    counts.append(" ").append(std::to_string(e.count));
    extras.push_back(&e);
  }

  std::ostringstream header;
  header.imbue(std::locale::classic());
  header.precision(9);
  header << "# .PCD v0.7 - Point Cloud Data file format (written by arsurf" << (seg ? ": label 0 = no surface" : "")
         << ")\n";
  // Gravity's "up", when known (built-in scenes, a source with an IMU): a comment line that arsurf reads back and
  // other readers skip.
  if (cloud.up) header << "# arsurf up " << cloud.up->x() << ' ' << cloud.up->y() << ' ' << cloud.up->z() << "\n";
  header << "VERSION 0.7\nFIELDS " << fields << "\nSIZE " << sizes << "\nTYPE " << types << "\nCOUNT " << counts
         << "\nWIDTH " << width << "\nHEIGHT " << height << "\nVIEWPOINT " << vp.x() << ' ' << vp.y() << ' '
         << vp.z() << " 1 0 0 0\nPOINTS " << cloud.size() << "\nDATA binary\n";
  Chunks chunks(os);
  std::string& out = chunks.bytes;
  out = header.str();
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const bool valid = cloud.isValid(i);
    // A missing point stays missing in every coordinate, whatever partial values it held.
    const Eigen::Vector3f p = valid ? cloud.positions[i] : core::missingPoint();
    putLe(out, p.x());
    putLe(out, p.y());
    putLe(out, p.z());
    if (rgb) {
      const core::Rgb& c = cloud.colors[i];
      putLe(out, static_cast<std::uint32_t>((std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b));
    }
    if (normals)
      for (int k = 0; k < 3; ++k) putLe(out, valid ? cloud.normals[i][k] : std::numeric_limits<float>::quiet_NaN());
    if (seg) {
      putLe(out, valid ? seg->labels[i] : 0u);
      putLe(out, valid ? seg->curvature[i] : std::numeric_limits<float>::quiet_NaN());
    }
    if (inputLabels) putLe(out, cloud.labels[i]);
    for (const core::ExtraField* e : extras) {
      const std::size_t b = e->pointBytes();
      out.append(reinterpret_cast<const char*>(e->bytes.data() + i * b), b);
    }
    chunks.pass();
  }
  return chunks.finish(name);
}

}  // namespace

Writer labelledPcd(const core::Cloud& cloud, const core::Segmentation& seg) {
  return [&cloud, &seg](std::ostream& os, const std::string& name) { return writePcd(os, name, cloud, &seg); };
}

Writer cloudPcd(const core::Cloud& cloud) {
  return [&cloud](std::ostream& os, const std::string& name) { return writePcd(os, name, cloud, nullptr); };
}

core::Result<Writer> labelledCloud(const std::filesystem::path& path, const core::Cloud& cloud,
                                   const core::Segmentation& seg) {
  const std::string ext = detail::lowerExtension(path);
  if (ext == ".ply") return labelledPly(cloud, seg);
  if (ext == ".pcd") return labelledPcd(cloud, seg);
  return core::makeError(detail::displayName(path) + ": unknown extension '" + ext +
                         "' for labelled output (expected .ply or .pcd)");
}

core::Status writeLabelledPly(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg) {
  return writeAtomically(path, labelledPly(cloud, seg));
}

core::Status writeLabelledPcd(const std::filesystem::path& path, const core::Cloud& cloud,
                              const core::Segmentation& seg) {
  return writeAtomically(path, labelledPcd(cloud, seg));
}

core::Status writeCloudPcd(const std::filesystem::path& path, const core::Cloud& cloud) {
  return writeAtomically(path, cloudPcd(cloud));
}

core::Status writeLabelled(const std::filesystem::path& path, const core::Cloud& cloud, const core::Segmentation& seg) {
  auto writer = labelledCloud(path, cloud, seg);
  if (!writer) return writer.error();
  return writeAtomically(path, writer.value());
}

}  // namespace arsurf::io
