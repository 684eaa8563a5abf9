// The renderer's GPU copy of the scene (renderer_impl.h): each part of a snapshot — cloud, segmentation,
// supervoxels, overlays, the AR models — uploaded again only when its snapshot changed, and the level-of-detail
// sample of a large cloud.
#include "renderer_impl.h"  // first: it includes glad's gl.h

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "arsurf/core/rng.h"
#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"

namespace arsurf::render {

using detail::Palette;
using detail::uploadColored;
using detail::uploadPalette;

namespace detail {

std::size_t uploadColored(VertexArray& va, const std::vector<Eigen::Vector3f>& positions,
                          const std::vector<core::Rgb>& colors) {
  va.ensure(2);
  glBindVertexArray(va.vao);
  std::size_t bytes = va.buffers[0].upload(GL_ARRAY_BUFFER, positions.data(), positions.size() * sizeof(positions[0]));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  bytes += va.buffers[1].upload(GL_ARRAY_BUFFER, colors.data(), colors.size() * sizeof(core::Rgb));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(core::Rgb), nullptr);
  glBindVertexArray(0);
  va.count = static_cast<GLsizei>(positions.size());
  return bytes;
}

// A palette as a texture buffer (RGBA8, texelFetch by index in the shaders); returns the bytes uploaded.
std::size_t uploadPalette(Buffer& buffer, const Texture& texture, const Palette& palette) {
  const std::size_t bytes = buffer.upload(GL_TEXTURE_BUFFER, palette.data(), palette.size() * 4);
  glBindTexture(GL_TEXTURE_BUFFER, texture.id);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, buffer.id);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  return bytes;
}

}  // namespace detail

void Renderer::Impl::sync() {
  const bool cloudChanged = scene.cloud != uploaded.cloud;
  if (cloudChanged) syncCloud();
  if (cloudChanged || scene.segmentation != uploaded.segmentation) syncSegmentation();
  if (cloudChanged || scene.supervoxels != uploaded.supervoxels) syncSupervoxels();
  if (scene.overlays != uploaded.overlays) syncOverlays();
}

void Renderer::Impl::syncCloud() {
  uploaded.cloud = scene.cloud;
  validIndex.clear();
  hasRgb = false;
  std::vector<Eigen::Vector3f> positions;
  std::vector<core::Rgb> colors;
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  if (const core::Cloud* c = scene.cloud.get()) {
    validIndex.reserve(c->size());
    positions.reserve(c->size());
    hasRgb = c->hasColors();
    if (hasRgb) colors.reserve(c->size());
    // The cloud's own order is kept: it is spatially coherent (image order for organized clouds), which software
    // rasterizers bin and cache far better than a shuffled order (measured: 2-3x faster frames in llvmpipe).
    for (std::size_t i = 0; i < c->size(); ++i)
      if (c->isValid(i)) validIndex.push_back(static_cast<std::uint32_t>(i));
    for (const std::uint32_t i : validIndex) {
      positions.push_back(c->positions[i]);
      if (hasRgb) colors.push_back(c->colors[i]);
      lo = lo.cwiseMin(c->positions[i]);
      hi = hi.cwiseMax(c->positions[i]);
    }
  }
  if (!positions.empty()) {
    center = 0.5f * (lo + hi);
    radius = std::max(0.5f * (hi - lo).norm(), 1e-3f);
  }
  glBindVertexArray(cloud.vao);
  counts.bytes += cloud.buffers[0].upload(GL_ARRAY_BUFFER, positions.data(), positions.size() * sizeof(positions[0]));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
  if (hasRgb) {
    counts.bytes += cloud.buffers[1].upload(GL_ARRAY_BUFFER, colors.data(), colors.size() * sizeof(core::Rgb));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(core::Rgb), nullptr);
  } else {
    cloud.buffers[1].reset();
    glDisableVertexAttribArray(1);
  }
  glBindVertexArray(0);
  cloud.count = static_cast<GLsizei>(positions.size());
  lodPoints = 0;  // the level-of-detail sample indexes the old points
  ++counts.positions;
}

void Renderer::Impl::syncSegmentation() {
  uploaded.segmentation = scene.segmentation;
  const core::Segmentation* seg = scene.segmentation.get();
  const core::Cloud* c = scene.cloud.get();
  hasSegmentation = seg && c && seg->labels.size() == c->size() && seg->curvature.size() == c->size();
  outlines.valid = polygons.valid = frames.valid = false;
  Palette palette{{kUnlabelledColor.r, kUnlabelledColor.g, kUnlabelledColor.b, 255}};
  glBindVertexArray(cloud.vao);
  if (hasSegmentation) {
    std::vector<std::uint32_t> labels(validIndex.size());
    std::vector<float> curvature(validIndex.size());
    for (std::size_t k = 0; k < validIndex.size(); ++k) {
      labels[k] = seg->labels[validIndex[k]];
      curvature[k] = seg->curvature[validIndex[k]];
    }
    counts.bytes += cloud.buffers[2].upload(GL_ARRAY_BUFFER, labels.data(), labels.size() * sizeof(labels[0]));
    glEnableVertexAttribArray(2);
    glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, sizeof(std::uint32_t), nullptr);
    counts.bytes += cloud.buffers[3].upload(GL_ARRAY_BUFFER, curvature.data(), curvature.size() * sizeof(float));
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    std::uint32_t maxId = 0;
    for (const auto& s : seg->surfaces) maxId = std::max(maxId, s.id);
    palette.resize(std::size_t(maxId) + 1, {kUnlabelledColor.r, kUnlabelledColor.g, kUnlabelledColor.b, 255});
    for (const auto& s : seg->surfaces) {
      const core::Rgb col = surfaceColor(s);
      palette[s.id] = {col.r, col.g, col.b, static_cast<std::uint8_t>(s.type == core::SurfaceType::Curved ? 0 : 255)};
    }
    autoCurvatureMax = render::autoCurvatureMax(*seg);
  } else {
    cloud.buffers[2].reset();
    cloud.buffers[3].reset();
    glDisableVertexAttribArray(2);
    glDisableVertexAttribArray(3);
    autoCurvatureMax = 1.0f;
  }
  glBindVertexArray(0);
  counts.bytes += uploadPalette(labelPalette, labelPaletteTex, palette);
  ++counts.labels;
}

void Renderer::Impl::syncSupervoxels() {
  uploaded.supervoxels = scene.supervoxels;
  const segment::SupervoxelGraph* g = scene.supervoxels.get();
  const core::Cloud* c = scene.cloud.get();
  hasSupervoxels = g && c && g->pointToSupervoxel.size() == c->size();
  centroids.valid = adjacency.valid = normals.valid = false;
  Palette palette{{kUnlabelledColor.r, kUnlabelledColor.g, kUnlabelledColor.b, 255}};
  glBindVertexArray(cloud.vao);
  if (hasSupervoxels) {
    std::vector<std::int32_t> index(validIndex.size());
    for (std::size_t k = 0; k < validIndex.size(); ++k) index[k] = g->pointToSupervoxel[validIndex[k]];
    counts.bytes += cloud.buffers[4].upload(GL_ARRAY_BUFFER, index.data(), index.size() * sizeof(index[0]));
    glEnableVertexAttribArray(4);
    glVertexAttribIPointer(4, 1, GL_INT, sizeof(std::int32_t), nullptr);
    palette.resize(std::max<std::size_t>(g->size(), 1));
    for (std::size_t i = 0; i < g->size(); ++i) {
      const core::Rgb col = supervoxelColor(static_cast<std::uint32_t>(i));
      palette[i] = {col.r, col.g, col.b, 255};
    }
  } else {
    cloud.buffers[4].reset();
    glDisableVertexAttribArray(4);
  }
  glBindVertexArray(0);
  counts.bytes += uploadPalette(supervoxelPalette, supervoxelPaletteTex, palette);
  ++counts.supervoxels;
}

void Renderer::Impl::syncOverlays() {
  uploaded.overlays = scene.overlays;
  pathRanges.clear();
  markerList.clear();
  std::vector<Eigen::Vector3f> positions;
  std::vector<core::Rgb> colors;
  if (const Overlays* o = scene.overlays.get()) {
    for (const Polyline& p : o->paths) {
      if (p.points.size() < 2) continue;
      PathRange r{static_cast<GLint>(positions.size()), 0, p.widthPx};
      for (std::size_t i = 0; i + 1 < p.points.size(); ++i) {
        positions.push_back(p.points[i]);
        positions.push_back(p.points[i + 1]);
        colors.push_back(p.color);
        colors.push_back(p.color);
      }
      r.count = static_cast<GLsizei>(positions.size()) - r.first;
      pathRanges.push_back(r);
    }
    markerList = o->markers;
    // Models: keep the GPU copies of the models still in use, upload the new ones, drop the rest.
    std::unordered_map<const core::Model*, GpuModel> kept;
    for (const ModelInstance& m : o->models) {
      if (!m.model) continue;
      auto it = models.find(m.model.get());
      if (it != models.end()) kept.emplace(it->first, std::move(it->second)), models.erase(it);
    }
    models = std::move(kept);
  } else {
    models.clear();
  }
  counts.bytes += uploadColored(paths, positions, colors);
  std::vector<Eigen::Vector3f> markerPositions;
  std::vector<core::Rgb> markerColors;
  for (const Marker& m : markerList) {
    markerPositions.push_back(m.position);
    markerColors.push_back(m.color);
  }
  counts.bytes += uploadColored(markers, markerPositions, markerColors);
  ++counts.overlays;
}

const Renderer::Impl::GpuModel& Renderer::Impl::gpuModel(const std::shared_ptr<const core::Model>& model) {
  auto it = models.find(model.get());
  if (it != models.end()) return it->second;
  GpuModel& g = models[model.get()];
  g.model = model;
  for (const core::Image& img : model->textures) {
    Texture& t = g.textures.emplace_back();
    glGenTextures(1, &t.id);
    glBindTexture(GL_TEXTURE_2D, t.id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, static_cast<GLsizei>(img.width), static_cast<GLsizei>(img.height), 0,
                 GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    counts.bytes += img.rgba.size();
  }
  glBindTexture(GL_TEXTURE_2D, 0);
  for (const core::MeshPart& part : model->parts) {
    GpuPart& p = g.parts.emplace_back();
    p.va.ensure(4);
    p.material = part.material;
    p.transform = part.transform;
    p.hasNormals = part.normals.size() == part.positions.size() && !part.normals.empty();
    p.hasUvs = part.uvs.size() == part.positions.size() && !part.uvs.empty();
    glBindVertexArray(p.va.vao);
    counts.bytes += p.va.buffers[0].upload(GL_ARRAY_BUFFER, part.positions.data(),
                                           part.positions.size() * sizeof(Eigen::Vector3f));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    if (p.hasNormals) {
      counts.bytes += p.va.buffers[1].upload(GL_ARRAY_BUFFER, part.normals.data(),
                                             part.normals.size() * sizeof(Eigen::Vector3f));
      glEnableVertexAttribArray(1);
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector3f), nullptr);
    }
    if (p.hasUvs) {
      counts.bytes += p.va.buffers[2].upload(GL_ARRAY_BUFFER, part.uvs.data(), part.uvs.size() * sizeof(Eigen::Vector2f));
      glEnableVertexAttribArray(2);
      glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, sizeof(Eigen::Vector2f), nullptr);
    }
    // Indices out of range would read outside the buffers: such triangles are dropped here (loaders report them).
    std::vector<std::uint32_t> indices;
    indices.reserve(part.indices.size());
    for (std::size_t i = 0; i + 2 < part.indices.size(); i += 3) {
      const std::uint32_t a = part.indices[i], b = part.indices[i + 1], c = part.indices[i + 2];
      if (a < part.positions.size() && b < part.positions.size() && c < part.positions.size())
        indices.insert(indices.end(), {a, b, c});
    }
    counts.bytes += p.va.buffers[3].upload(GL_ELEMENT_ARRAY_BUFFER, indices.data(), indices.size() * 4);
    p.indexCount = static_cast<GLsizei>(indices.size());
    glBindVertexArray(0);
  }
  ++counts.models;
  return g;
}

// A uniform random sample of `points` of the uploaded points, as indices in increasing order (so the sample keeps
// the cloud's spatial coherence), built once per cloud and size. Seeded: the same picture every time.
void Renderer::Impl::ensureLod(GLsizei points) {
  if (lodPoints == points) return;
  const auto n = static_cast<std::uint32_t>(cloud.count);
  std::vector<std::uint32_t> all(n);
  for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
  core::Rng rng(0x10d5a3b1eu);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(points); ++i) std::swap(all[i], all[i + rng.below(n - i)]);
  all.resize(static_cast<std::size_t>(points));
  std::sort(all.begin(), all.end());
  glBindVertexArray(cloud.vao);
  counts.bytes += cloud.buffers[5].upload(GL_ELEMENT_ARRAY_BUFFER, all.data(), all.size() * sizeof(std::uint32_t));
  glBindVertexArray(0);
  lodPoints = points;
}

}  // namespace arsurf::render
