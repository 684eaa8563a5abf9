// Layer geometry on the CPU: outlines, supervoxel graph, normals, plane frames, curvature range, legend.
#include "arsurf/render/layers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "arsurf/core/geometry.h"
#include "arsurf/render/palette.h"

namespace arsurf::render {
namespace {

core::Rgb scaled(core::Rgb c, float f) {
  auto s = [f](std::uint8_t v) { return static_cast<std::uint8_t>(std::clamp(std::lround(v * f), 0L, 255L)); };
  return {s(c.r), s(c.g), s(c.b)};
}

void addSegment(LineSet& out, const Eigen::Vector3f& a, const Eigen::Vector3f& b, core::Rgb c) {
  out.positions.push_back(a);
  out.positions.push_back(b);
  out.colors.push_back(c);
  out.colors.push_back(c);
}

std::vector<std::uint8_t> organizedOutline(const core::Cloud& cloud, const std::vector<std::uint32_t>& labels) {
  const std::int64_t w = cloud.width, h = cloud.height;
  std::vector<std::uint8_t> mask(cloud.size(), 0);
  // The label seen from (u, v) in direction (du, dv): the first valid pixel within kGap steps (single dropouts
  // inside a surface are not its boundary), -1 past a wider gap (the surface ends there), -2 past the image edge
  // (the frame of the picture is not an outline).
  constexpr int kGap = 3;
  auto seen = [&](std::int64_t u, std::int64_t v, int du, int dv) -> std::int64_t {
    for (int step = 1; step <= kGap; ++step) {
      const std::int64_t x = u + du * step, y = v + dv * step;
      if (x < 0 || y < 0 || x >= w || y >= h) return -2;
      const std::size_t i = static_cast<std::size_t>(y * w + x);
      if (cloud.isValid(i)) return labels[i];
    }
    return -1;
  };
  for (std::int64_t v = 0; v < h; ++v)
    for (std::int64_t u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v * w + u);
      if (!cloud.isValid(i) || labels[i] == 0) continue;
      const std::int64_t l = labels[i];
      for (const auto& [du, dv] : {std::pair{-1, 0}, std::pair{1, 0}, std::pair{0, -1}, std::pair{0, 1}}) {
        const std::int64_t n = seen(u, v, du, dv);
        if (n != l && n != -2) {
          mask[i] = 1;
          break;
        }
      }
    }
  return mask;
}

std::vector<std::uint8_t> unorganizedOutline(const core::Cloud& cloud, const std::vector<std::uint32_t>& labels) {
  std::vector<std::uint8_t> mask(cloud.size(), 0);
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY), hi = -lo;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (cloud.isValid(i)) {
      lo = lo.cwiseMin(cloud.positions[i]);
      hi = hi.cwiseMax(cloud.positions[i]);
      ++valid;
    }
  if (valid == 0) return mask;
  using Key = std::uint64_t;  // 21 bits per axis
  auto keyOf = [&](const Eigen::Vector3f& p, float cell) -> Key {
    const Eigen::Vector3f q = (p - lo) / cell;
    auto c = [](float x) { return static_cast<Key>(std::clamp(x, 0.0f, 2097151.0f)); };
    return c(q.x()) | (c(q.y()) << 21) | (c(q.z()) << 42);
  };
  // Grow the cell until occupied cells hold about eight points on average: a surface sampled at spacing s has
  // about (cell/s)² points per cell, so this lands near 3 s whatever the cloud's scale.
  float cell = std::max((hi - lo).maxCoeff(), 1e-6f) / 2048.0f;
  std::unordered_map<Key, std::uint32_t> count;
  for (int iter = 0; iter < 20; ++iter, cell *= 1.5f) {
    count.clear();
    for (std::size_t i = 0; i < cloud.size(); ++i)
      if (cloud.isValid(i)) ++count[keyOf(cloud.positions[i], cell)];
    if (static_cast<double>(valid) / static_cast<double>(count.size()) >= 8.0) break;
  }
  // Per cell: its label when all its points share one, else kMixed.
  constexpr std::uint64_t kMixed = ~0ull;
  std::unordered_map<Key, std::uint64_t> cellLabel;
  cellLabel.reserve(count.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i)) continue;
    auto [it, inserted] = cellLabel.try_emplace(keyOf(cloud.positions[i], cell), labels[i]);
    if (!inserted && it->second != labels[i]) it->second = kMixed;
  }
  auto borders = [&](Key k, std::uint32_t label) {
    const std::int64_t x = k & 2097151, y = (k >> 21) & 2097151, z = k >> 42;
    for (std::int64_t dz = -1; dz <= 1; ++dz)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dx = -1; dx <= 1; ++dx) {
          if (x + dx < 0 || y + dy < 0 || z + dz < 0) continue;
          const Key n = Key(x + dx) | (Key(y + dy) << 21) | (Key(z + dz) << 42);
          const auto it = cellLabel.find(n);
          if (it != cellLabel.end() && it->second != label) return true;
        }
    return false;
  };
  std::unordered_map<Key, bool> cellBorder;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!cloud.isValid(i) || labels[i] == 0) continue;
    const Key k = keyOf(cloud.positions[i], cell);
    auto [it, inserted] = cellBorder.try_emplace(k, false);
    if (inserted) it->second = borders(k, labels[i]);
    if (it->second || cellLabel[k] == kMixed) mask[i] = 1;
  }
  return mask;
}

}  // namespace

std::vector<std::uint8_t> outlineMask(const core::Cloud& cloud, const std::vector<std::uint32_t>& labels) {
  if (labels.size() != cloud.size()) return std::vector<std::uint8_t>(cloud.size(), 0);
  return cloud.organized() ? organizedOutline(cloud, labels) : unorganizedOutline(cloud, labels);
}

PointSet outlinePoints(const core::Cloud& cloud, const core::Segmentation& seg) {
  PointSet out;
  const auto mask = outlineMask(cloud, seg.labels);
  std::vector<core::Rgb> colorOf(seg.surfaces.size() + 1, kUnlabelledColor);
  for (const auto& s : seg.surfaces)
    if (s.id < colorOf.size()) colorOf[s.id] = scaled(surfaceColor(s), 0.45f);
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] && seg.labels[i] < colorOf.size()) {
      out.positions.push_back(cloud.positions[i]);
      out.colors.push_back(colorOf[seg.labels[i]]);
    }
  return out;
}

LineSet boundaryLines(const core::Segmentation& seg) {
  LineSet out;
  for (const auto& s : seg.surfaces) {
    const std::vector<Eigen::Vector3f> ends = core::outlineEnds(s);
    if (ends.empty()) continue;
    const core::Rgb color = scaled(surfaceColor(s), 0.45f);
    // A plane's outline 5 mm off it toward the sensor, so that its points do not hide it; a primitive's as is.
    const Eigen::Vector3f lift = s.type == core::SurfaceType::Plane ? Eigen::Vector3f(0.005f * s.normal.normalized())
                                                                    : Eigen::Vector3f::Zero();
    for (std::size_t k = 0; k + 1 < ends.size(); k += 2) addSegment(out, ends[k] + lift, ends[k + 1] + lift, color);
  }
  return out;
}

PointSet supervoxelCentroids(const segment::SupervoxelGraph& graph) {
  PointSet out;
  out.positions = graph.centroids;
  out.colors.assign(graph.size(), core::Rgb{250, 250, 250});
  return out;
}

LineSet supervoxelAdjacency(const segment::SupervoxelGraph& graph) {
  LineSet out;
  out.positions.reserve(graph.edgeCount() * 2);
  out.colors.reserve(graph.edgeCount() * 2);
  for (std::size_t i = 0; i < graph.size(); ++i)
    for (const std::uint32_t j : graph.neighbours(i))
      if (j > i) addSegment(out, graph.centroids[i], graph.centroids[j], core::Rgb{40, 42, 48});
  return out;
}

LineSet normalLines(const segment::SupervoxelGraph& graph, float lengthM) {
  LineSet out;
  for (std::size_t i = 0; i < graph.size(); ++i) {
    const Eigen::Vector3f& n = graph.normals[i];
    const Eigen::Vector3f c = (n.cwiseAbs() * 255.0f).cwiseMin(255.0f);
    addSegment(out, graph.centroids[i], graph.centroids[i] + lengthM * n,
               core::Rgb{static_cast<std::uint8_t>(c.x()), static_cast<std::uint8_t>(c.y()),
                         static_cast<std::uint8_t>(c.z())});
  }
  return out;
}

LineSet planeFrames(const core::Cloud& cloud, const core::Segmentation& seg) {
  LineSet out;
  std::vector<core::Moments> moments(seg.surfaces.size());
  for (std::size_t i = 0; i < seg.labels.size() && i < cloud.size(); ++i) {
    const std::uint32_t l = seg.labels[i];
    if (l > 0 && l <= moments.size() && cloud.isValid(i)) moments[l - 1].add(cloud.positions[i]);
  }
  for (const auto& s : seg.surfaces) {
    if (s.type != core::SurfaceType::Plane || s.id == 0 || s.id > moments.size() || moments[s.id - 1].empty())
      continue;
    const core::PcaFit fit = moments[s.id - 1].pca();
    const float len = std::clamp(0.3f * std::sqrt(std::max(s.area, 0.0f)), 0.05f, 0.5f);
    const Eigen::Vector3f o = fit.centroid;
    addSegment(out, o, o + len * fit.axes.col(0).normalized(), core::Rgb{235, 64, 52});
    addSegment(out, o, o + len * fit.axes.col(1).normalized(), core::Rgb{76, 201, 73});
    addSegment(out, o, o + len * s.normal.normalized(), core::Rgb{66, 133, 244});
  }
  return out;
}

float autoCurvatureMax(const core::Segmentation& seg) {
  std::vector<float> values;
  values.reserve(seg.curvature.size());
  for (std::size_t i = 0; i < seg.curvature.size() && i < seg.labels.size(); ++i)
    if (seg.labels[i] != 0 && std::isfinite(seg.curvature[i])) values.push_back(std::abs(seg.curvature[i]));
  if (values.empty()) return 1.0f;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(0.98 * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  const float p = values[k];
  if (!(p > 0.0f)) return 1.0f;
  const float decade = std::pow(10.0f, std::floor(std::log10(p)));
  for (const float step : {1.0f, 2.0f, 5.0f, 10.0f})
    if (p <= step * decade * 1.0001f) return std::max(step * decade, 0.01f);
  return 10.0f * decade;
}

std::vector<LegendEntry> labelLegend(const core::Segmentation& seg, std::size_t maxEntries) {
  std::vector<LegendEntry> out;
  std::size_t planes = 0, curved = 0;
  for (const auto& s : seg.surfaces) (s.type == core::SurfaceType::Plane ? planes : curved)++;
  char line[160];
  std::snprintf(line, sizeof line, "%zu surfaces: %zu planes, %zu curved", seg.surfaces.size(), planes, curved);
  out.push_back({core::Rgb{235, 235, 235}, false, false, line});
  std::vector<const core::Surface*> bySize;
  for (const auto& s : seg.surfaces) bySize.push_back(&s);
  std::stable_sort(bySize.begin(), bySize.end(),
                   [](const core::Surface* a, const core::Surface* b) { return a->pointCount > b->pointCount; });
  for (std::size_t i = 0; i < bySize.size() && i < maxEntries; ++i) {
    const core::Surface& s = *bySize[i];
    const bool isCurved = s.type == core::SurfaceType::Curved;
    // "#3 other, sphere": its kind when it has one, then its shape (a plane, or the primitive it was fitted as;
    // "curved" for a curved surface not fitted yet).
    const std::string kind(core::toString(s.kind));
    const std::string shape(isCurved && s.primitive.shape == core::Shape::Plane ? "curved"
                                                                                 : core::toString(s.primitive.shape));
    std::snprintf(line, sizeof line, "#%u %s%s%s  %u pts  %.2f m\xc2\xb2", s.id, kind.c_str(), kind.empty() ? "" : ", ",
                  shape.c_str(), s.pointCount, static_cast<double>(s.area));
    out.push_back({surfaceColor(s), isCurved, true, line});
  }
  if (bySize.size() > maxEntries) {
    std::snprintf(line, sizeof line, "... and %zu more", bySize.size() - maxEntries);
    out.push_back({core::Rgb{170, 170, 170}, false, false, line});
  }
  return out;
}

}  // namespace arsurf::render
