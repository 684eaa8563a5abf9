// Model sampling, combination and reprojection. The nearest-sample queries use PCL's k-d tree (FLANN), PRIVATE here.
#include "arsurf/ar/augment.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "arsurf/core/rng.h"

namespace arsurf::ar {
namespace {

core::Rgb shade(const core::Model& model, int materialIndex, const Eigen::Vector2f& uv) {
  core::Material mat;
  if (materialIndex >= 0 && static_cast<std::size_t>(materialIndex) < model.materials.size())
    mat = model.materials[static_cast<std::size_t>(materialIndex)];
  Eigen::Vector4f c = mat.baseColor;
  if (mat.texture >= 0 && static_cast<std::size_t>(mat.texture) < model.textures.size()) {
    const core::Image& t = model.textures[static_cast<std::size_t>(mat.texture)];
    if (!t.empty()) {
      auto wrap = [](float v) { return v - std::floor(v); };  // glTF's default REPEAT
      const auto x = std::min(t.width - 1, static_cast<std::uint32_t>(wrap(uv.x()) * float(t.width)));
      const auto y = std::min(t.height - 1, static_cast<std::uint32_t>(wrap(uv.y()) * float(t.height)));
      const std::uint8_t* p = t.pixel(x, y);
      c = c.cwiseProduct(Eigen::Vector4f(p[0], p[1], p[2], p[3]) / 255.0f);
    }
  }
  auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(c.x()), byte(c.y()), byte(c.z())};
}

// Calls f(a, b, c) for each triangle of the model in the cloud's frame (indices out of range skipped).
template <class F>
void forEachTriangle(const core::Model& model, const Eigen::Matrix4f& pose, F&& f) {
  for (const core::MeshPart& part : model.parts) {
    const Eigen::Matrix4f m = pose * part.transform;
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const std::uint32_t i0 = part.indices[t], i1 = part.indices[t + 1], i2 = part.indices[t + 2];
      if (i0 >= part.positions.size() || i1 >= part.positions.size() || i2 >= part.positions.size()) continue;
      f((m * part.positions[i0].homogeneous()).hnormalized(), (m * part.positions[i1].homogeneous()).hnormalized(),
        (m * part.positions[i2].homogeneous()).hnormalized());
    }
  }
}

}  // namespace

ModelSamples sampleModel(const core::Model& model, const Eigen::Matrix4f& pose, float spacingM, std::uint64_t seed) {
  ModelSamples out;
  core::Rng rng(seed);
  // The whole surface first, so that the number of samples is bounded before any is made.
  double area = 0.0;
  std::size_t triangles = 0;
  forEachTriangle(model, pose, [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    area += 0.5 * double((b - a).cross(c - a).norm());
    ++triangles;
  });
  // A triangle gives its expected count rounded up at most, so the total stays within area / spacing² plus one a
  // triangle: the spacing leaves room for that. (A model of more triangles than kMaxModelSamples gets at most one
  // sample a triangle, most of them none.)
  double spacing = double(spacingM);
  const double room = double(kMaxModelSamples) - double(std::min(triangles, kMaxModelSamples / 2));
  if (area / (spacing * spacing) + double(triangles) > double(kMaxModelSamples)) spacing = std::sqrt(area / room);
  out.spacingM = float(spacing);
  const double perArea = 1.0 / (spacing * spacing);
  for (const core::MeshPart& part : model.parts) {
    const Eigen::Matrix4f m = pose * part.transform;
    const bool uvs = part.uvs.size() == part.positions.size();
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
      const std::uint32_t i0 = part.indices[t], i1 = part.indices[t + 1], i2 = part.indices[t + 2];
      if (i0 >= part.positions.size() || i1 >= part.positions.size() || i2 >= part.positions.size()) continue;
      const Eigen::Vector3f a = (m * part.positions[i0].homogeneous()).hnormalized();
      const Eigen::Vector3f b = (m * part.positions[i1].homogeneous()).hnormalized();
      const Eigen::Vector3f c = (m * part.positions[i2].homogeneous()).hnormalized();
      const double expected = 0.5 * double((b - a).cross(c - a).norm()) * perArea;
      std::size_t k = static_cast<std::size_t>(expected);
      if (rng.uniform() < expected - double(k)) ++k;
      for (std::size_t s = 0; s < k; ++s) {
        float u = float(rng.uniform()), v = float(rng.uniform());
        if (u + v > 1.0f) u = 1.0f - u, v = 1.0f - v;  // fold the square onto the triangle: uniform by area
        out.positions.push_back(a + u * (b - a) + v * (c - a));
        const Eigen::Vector2f uv = uvs ? Eigen::Vector2f(part.uvs[i0] + u * (part.uvs[i1] - part.uvs[i0]) +
                                                         v * (part.uvs[i2] - part.uvs[i0]))
                                       : Eigen::Vector2f::Zero();
        out.colors.push_back(shade(model, part.material, uv));
      }
    }
  }
  return out;
}

core::Cloud combine(const core::Cloud& cloud, const ModelSamples& samples) {
  core::Cloud out;
  out.viewpoint = cloud.sensorOrigin();
  out.up = cloud.up;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    out.positions.push_back(cloud.positions[i]);
    out.colors.push_back(cloud.hasColors() ? cloud.colors[i] : core::Rgb{180, 180, 180});
  }
  out.positions.insert(out.positions.end(), samples.positions.begin(), samples.positions.end());
  out.colors.insert(out.colors.end(), samples.colors.begin(), samples.colors.end());
  out.width = static_cast<std::uint32_t>(out.positions.size());
  out.height = 1;
  return out;
}

core::Cloud reproject(const core::Cloud& cloud, const ModelSamples& samples, float maxDistanceM, std::size_t* changed) {
  core::Cloud out = cloud;
  if (out.colors.empty()) out.colors.assign(out.size(), core::Rgb{180, 180, 180});
  std::size_t n = 0;
  if (!samples.positions.empty()) {
    auto pts = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    pts->reserve(samples.positions.size());
    for (const auto& p : samples.positions) pts->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(pts);
    std::vector<int> index(1);
    std::vector<float> d2(1);
    const float limit2 = maxDistanceM * maxDistanceM;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!out.isValid(i)) continue;
      const Eigen::Vector3f& p = out.positions[i];
      if (tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, index, d2) == 1 && d2[0] <= limit2) {
        out.colors[i] = samples.colors[static_cast<std::size_t>(index[0])];
        ++n;
      }
    }
  }
  if (changed) *changed = n;
  return out;
}

}  // namespace arsurf::ar
