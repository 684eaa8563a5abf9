// Converting PCLPointCloud2 to core::Cloud: one pass over the packed points, field readers chosen once per field.
#include "blob_to_cloud.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>
#include <sstream>

#include "arsurf/core/limits.h"

namespace arsurf::io::detail {

namespace {

template <class T>
double loadAs(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return static_cast<double>(v);
}

using Loader = double (*)(const std::uint8_t*);

Loader loaderFor(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
      return &loadAs<std::int8_t>;
    case pcl::PCLPointField::UINT8:
      return &loadAs<std::uint8_t>;
    case pcl::PCLPointField::INT16:
      return &loadAs<std::int16_t>;
    case pcl::PCLPointField::UINT16:
      return &loadAs<std::uint16_t>;
    case pcl::PCLPointField::INT32:
      return &loadAs<std::int32_t>;
    case pcl::PCLPointField::UINT32:
      return &loadAs<std::uint32_t>;
    case pcl::PCLPointField::INT64:
      return &loadAs<std::int64_t>;
    case pcl::PCLPointField::UINT64:
      return &loadAs<std::uint64_t>;
    case pcl::PCLPointField::FLOAT32:
      return &loadAs<float>;
    case pcl::PCLPointField::FLOAT64:
      return &loadAs<double>;
    default:
      return nullptr;
  }
}

std::size_t fieldBytes(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8:
    case pcl::PCLPointField::UINT8:
      return 1;
    case pcl::PCLPointField::INT16:
    case pcl::PCLPointField::UINT16:
      return 2;
    case pcl::PCLPointField::INT32:
    case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32:
      return 4;
    case pcl::PCLPointField::INT64:
    case pcl::PCLPointField::UINT64:
    case pcl::PCLPointField::FLOAT64:
      return 8;
    default:
      return 0;
  }
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& blob, const char* name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::string formatValue(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

}  // namespace

core::Result<core::Cloud> blobToCloud(const pcl::PCLPointCloud2& blob, const std::string& name) {
  const std::size_t n = std::size_t{blob.width} * blob.height;
  if (n == 0) return core::makeError(name + ": no points");
  // The sides come from the file (a PLY camera element can set them after the data was sized): overflow-checked.
  const auto bytes = core::checkedMul(n, blob.point_step);
  if (blob.point_step == 0 || !bytes || blob.data.size() < *bytes)
    return core::makeError(name + ": the reader returned " + std::to_string(blob.data.size()) + " bytes for " +
                           std::to_string(n) + " points of " + std::to_string(blob.point_step) + " bytes");

  // Every field must lie inside the point: a reader bug or odd file must not make us read past a point's end.
  auto usable = [&](const pcl::PCLPointField* f, std::size_t minBytes) {
    return f && loaderFor(f->datatype) && f->count >= 1 && f->offset + minBytes <= blob.point_step;
  };
  const pcl::PCLPointField* axes[3] = {findField(blob, "x"), findField(blob, "y"), findField(blob, "z")};
  for (int a = 0; a < 3; ++a) {
    const char* axis = a == 0 ? "x" : a == 1 ? "y" : "z";
    if (!axes[a]) return core::makeError(name + ": no '" + axis + "' field");
    const auto t = axes[a]->datatype;
    if ((t != pcl::PCLPointField::FLOAT32 && t != pcl::PCLPointField::FLOAT64) || !usable(axes[a], fieldBytes(t)))
      return core::makeError(name + ": field '" + std::string(axis) + "' is not a float");
  }
  const Loader axisLoad[3] = {loaderFor(axes[0]->datatype), loaderFor(axes[1]->datatype), loaderFor(axes[2]->datatype)};

  const pcl::PCLPointField* rgb = findField(blob, "rgb");
  if (!rgb) rgb = findField(blob, "rgba");
  // Packed colour is 4 bytes (float or uint32 bit pattern); anything else is not the PCL convention, so ignored.
  if (rgb &&
      !(usable(rgb, 4) && (rgb->datatype == pcl::PCLPointField::FLOAT32 ||
                           rgb->datatype == pcl::PCLPointField::UINT32 || rgb->datatype == pcl::PCLPointField::INT32)))
    rgb = nullptr;

  const pcl::PCLPointField* normal[3] = {findField(blob, "normal_x"), findField(blob, "normal_y"),
                                         findField(blob, "normal_z")};
  bool hasNormals = true;
  for (const auto* f : normal) hasNormals = hasNormals && usable(f, f ? fieldBytes(f->datatype) : 0);
  Loader normalLoad[3] = {nullptr, nullptr, nullptr};
  if (hasNormals)
    for (int a = 0; a < 3; ++a) normalLoad[a] = loaderFor(normal[a]->datatype);

  const pcl::PCLPointField* label = findField(blob, "label");
  if (label && !usable(label, fieldBytes(label->datatype))) label = nullptr;
  const Loader labelLoad = label ? loaderFor(label->datatype) : nullptr;

  // The other fields, kept byte for byte (core::ExtraField): not the ones read above, not PCL's padding ("_"),
  // each once, and only those that lie inside the point.
  std::vector<std::uint32_t> extraOffset;  // in the point, of cloud.extras[k]
  core::Cloud cloud;
  for (const auto& f : blob.fields) {
    static constexpr const char* kRead[] = {"x", "y", "z", "rgb", "rgba", "normal_x", "normal_y", "normal_z", "label"};
    bool known = f.name.empty() || f.name[0] == '_';
    for (const char* r : kRead) known = known || f.name == r;
    for (const core::ExtraField& e : cloud.extras) known = known || e.name == f.name;
    const std::size_t size = fieldBytes(f.datatype);
    const auto span = core::checkedMul(size, std::size_t{f.count});
    if (known || size == 0 || f.count == 0 || !span || f.offset + *span > blob.point_step) continue;
    const bool real = f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::FLOAT64;
    const bool sign = f.datatype == pcl::PCLPointField::INT8 || f.datatype == pcl::PCLPointField::INT16 ||
                      f.datatype == pcl::PCLPointField::INT32 || f.datatype == pcl::PCLPointField::INT64;
    core::ExtraField e;
    e.name = f.name;
    e.type = real ? 'F' : sign ? 'I' : 'U';
    e.size = static_cast<std::uint8_t>(size);
    e.count = f.count;
    e.bytes.reserve(n * *span);
    cloud.extras.push_back(std::move(e));
    extraOffset.push_back(f.offset);
  }

  const bool organized = blob.height > 1;
  cloud.positions.reserve(n);
  if (rgb) cloud.colors.reserve(n);
  if (hasNormals) cloud.normals.reserve(n);
  if (label) cloud.labels.reserve(n);

  std::size_t valid = 0;
  const std::uint8_t* base = blob.data.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = base + i * blob.point_step;
    double c[3];
    int nans = 0;
    for (int a = 0; a < 3; ++a) {
      c[a] = axisLoad[a](p + axes[a]->offset);
      nans += std::isnan(c[a]) ? 1 : 0;
    }
    // (0, 0, NaN) is how some writers mark a missing pixel (x = (u - cx) d / f with d = 0, then z = NaN): 71880
    // points of mOSD's learn5.pcd, all with label 0. It is a missing point, not a corrupt one.
    const bool zeroXyNanZ = nans == 1 && std::isnan(c[2]) && c[0] == 0.0 && c[1] == 0.0;
    if (nans == 3 || zeroXyNanZ) {
      if (!organized) continue;  // unorganized: a missing point carries no information
      cloud.positions.push_back(core::missingPoint());
    } else {
      if (nans != 0)
        return core::makeError(name + ": point " + std::to_string(i) + " has some but not all coordinates NaN (" +
                               formatValue(c[0]) + ", " + formatValue(c[1]) + ", " + formatValue(c[2]) + ")");
      for (int a = 0; a < 3; ++a)
        if (!std::isfinite(c[a]) || std::abs(c[a]) > kMaxCoordinate)
          return core::makeError(name + ": point " + std::to_string(i) + " has coordinate " +
                                 (a == 0   ? "x"
                                  : a == 1 ? "y"
                                           : "z") +
                                 " = " + formatValue(c[a]) +
                                 (std::isfinite(c[a]) ? " (|value| > 1e8 m)" : " (not finite)"));
      cloud.positions.emplace_back(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]));
      ++valid;
    }
    for (std::size_t k = 0; k < cloud.extras.size(); ++k) {
      core::ExtraField& e = cloud.extras[k];
      const std::uint8_t* from = p + extraOffset[k];
      e.bytes.insert(e.bytes.end(), from, from + e.pointBytes());
    }
    if (rgb) {
      std::uint32_t packed = 0;
      std::memcpy(&packed, p + rgb->offset, 4);
      cloud.colors.push_back({static_cast<std::uint8_t>((packed >> 16) & 0xFF),
                              static_cast<std::uint8_t>((packed >> 8) & 0xFF),
                              static_cast<std::uint8_t>(packed & 0xFF)});
    }
    if (hasNormals)
      cloud.normals.emplace_back(static_cast<float>(normalLoad[0](p + normal[0]->offset)),
                                 static_cast<float>(normalLoad[1](p + normal[1]->offset)),
                                 static_cast<float>(normalLoad[2](p + normal[2]->offset)));
    if (label) {
      const double l = labelLoad(p + label->offset);
      // Negative or NaN labels (some datasets write -1 for "unlabelled") become 0, the "no surface" label.
      const bool inRange = l >= 0.0 && l <= static_cast<double>(std::numeric_limits<std::uint32_t>::max());
      cloud.labels.push_back(inRange ? static_cast<std::uint32_t>(l) : 0u);
    }
  }
  if (valid == 0) return core::makeError(name + ": no valid points (all NaN)");

  if (organized) {
    cloud.width = blob.width;
    cloud.height = blob.height;
  } else {
    cloud.width = static_cast<std::uint32_t>(cloud.positions.size());
    cloud.height = 1;
  }
  return cloud;
}

}  // namespace arsurf::io::detail
