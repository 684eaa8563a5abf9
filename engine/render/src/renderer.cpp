// Renderer: the GPU copy of one Scene, re-uploaded part by part when a snapshot changes, and one draw path shared by
// every context (window or off screen). Three tiers of change (Polyscope's): render-only values are uniforms, a view
// change picks another program or skips a layer, a data change (a new snapshot) re-uploads that part alone.
#include "arsurf/render/renderer.h"

#include "gl_util.h"  // first: glad's gl.h must precede any other GL header

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_map>

#include "arsurf/core/rng.h"
#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"
#include "font.h"

namespace arsurf::render {

using detail::Buffer;
using detail::Program;
using detail::Texture;
using detail::VertexArray;

namespace {

constexpr int kColormapSize = 256;
constexpr float kLegendFontPx = 13.0f;
constexpr float kDepthBias = 0.0015f;  // NDC depth by which dots and lines are pulled toward the eye

struct OverlayVertex {
  float x, y, u, v;
  std::uint8_t r, g, b, a;
  bool operator==(const OverlayVertex&) const = default;
};

// Overlay draw batches, drawn in this order: boxes and solid swatches, hatched swatches, the colour bar, text.
enum OverlayBatch { kBatchSolid = 0, kBatchHatched = 1, kBatchColorbar = 2, kBatchText = 3, kBatches = 4 };
constexpr std::array<int, kBatches> kBatchShaderMode{0, 3, 2, 1};

struct Rgba {
  std::uint8_t r, g, b, a;
};

void addQuad(std::vector<OverlayVertex>& out, float x0, float y0, float x1, float y1, Rgba c, float u0 = 0,
             float v0 = 0, float u1 = 1, float v1 = 1) {
  const OverlayVertex a{x0, y0, u0, v0, c.r, c.g, c.b, c.a}, b{x1, y0, u1, v0, c.r, c.g, c.b, c.a},
      d{x1, y1, u1, v1, c.r, c.g, c.b, c.a}, e{x0, y1, u0, v1, c.r, c.g, c.b, c.a};
  out.insert(out.end(), {a, b, d, a, d, e});
}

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

using Palette = std::vector<std::array<std::uint8_t, 4>>;

// A palette as a texture buffer (RGBA8, texelFetch by index in the shaders); returns the bytes uploaded.
std::size_t uploadPalette(Buffer& buffer, const Texture& texture, const Palette& palette) {
  const std::size_t bytes = buffer.upload(GL_TEXTURE_BUFFER, palette.data(), palette.size() * 4);
  glBindTexture(GL_TEXTURE_BUFFER, texture.id);
  glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, buffer.id);
  glBindTexture(GL_TEXTURE_BUFFER, 0);
  return bytes;
}

void setMatrix(const Program& p, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(p.uniform(name), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL expects
}

std::string formatNumber(float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", static_cast<double>(v));
  return buf;
}

}  // namespace

struct Renderer::Impl {
  // A layer computed on the CPU (layers.h) and uploaded once per snapshot (and per parameter, e.g. normal length).
  struct Layer {
    VertexArray va;
    bool valid = false;
    float key = 0.0f;
  };
  struct GpuPart {
    VertexArray va;  // buffers: 0 positions, 1 normals, 2 uvs, 3 indices
    GLsizei indexCount = 0;
    int material = -1;
    Eigen::Matrix4f transform = Eigen::Matrix4f::Identity();
    bool hasNormals = false, hasUvs = false;
  };
  struct GpuModel {
    std::shared_ptr<const core::Model> model;
    std::vector<GpuPart> parts;
    std::vector<Texture> textures;
  };
  struct PathRange {
    GLint first = 0;
    GLsizei count = 0;
    float widthPx = 1.0f;
  };

  Scene scene;     // what draw() shows
  Scene uploaded;  // the snapshots the GPU buffers hold
  UploadCounts counts;

  std::array<Program, 4> cloudPrograms;  // by ColorMode
  Program dots, lines, mesh, overlay;
  detail::Font font{kLegendFontPx};

  GLuint fbo = 0, colorRb = 0, depthRb = 0;
  int fbWidth = 0, fbHeight = 0;

  VertexArray cloud;  // buffers: 0 positions, 1 rgb, 2 label, 3 curvature, 4 supervoxel, 5 level-of-detail indices
  GLsizei lodPoints = 0;  // size of the sample in buffer 5 (0 = none built)
  std::vector<std::uint32_t> validIndex;  // cloud index of each uploaded point
  bool hasRgb = false, hasSegmentation = false, hasSupervoxels = false;
  Eigen::Vector3f center = Eigen::Vector3f::Zero();
  float radius = 1.0f;
  float autoCurvatureMax = 1.0f;
  Buffer labelPalette, supervoxelPalette;
  Texture labelPaletteTex, supervoxelPaletteTex, colormap, fontAtlas;

  Layer outlines, centroids, adjacency, normals, frames;
  VertexArray paths, markers;
  std::vector<PathRange> pathRanges;
  std::vector<Marker> markerList;
  std::unordered_map<const core::Model*, GpuModel> models;

  VertexArray overlayVa;
  std::vector<OverlayVertex> overlayVertices;  // what overlayVa holds
  std::array<GLsizei, kBatches + 1> overlayOffsets{};

  core::Status init();
  void sync();
  void syncCloud();
  void syncSegmentation();
  void syncSupervoxels();
  void syncOverlays();
  const GpuModel& gpuModel(const std::shared_ptr<const core::Model>& model);
  void ensureLod(GLsizei points);
  core::Status ensureFramebuffer(int w, int h);
  void updateLayers(const ViewOptions& view);
  void buildOverlay(const ViewOptions& view, int h, std::array<std::vector<OverlayVertex>, kBatches>& out) const;
  void drawOverlay(const ViewOptions& view, int w, int h);
  void destroyFramebuffer() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (colorRb) glDeleteRenderbuffers(1, &colorRb);
    if (depthRb) glDeleteRenderbuffers(1, &depthRb);
    fbo = colorRb = depthRb = 0;
    fbWidth = fbHeight = 0;
  }
};

core::Status Renderer::Impl::init() {
  static constexpr std::array<const char*, 4> kModes{"#define COLOR_MODE 0", "#define COLOR_MODE 1",
                                                     "#define COLOR_MODE 2", "#define COLOR_MODE 3"};
  for (int m = 0; m < 4; ++m) {
    auto p = Program::build("cloud.vert", "cloud.frag", {}, kModes[m]);
    if (!p) return p.error();
    cloudPrograms[m] = std::move(p.value());
  }
  struct Spec {
    Program* out;
    const char *vert, *frag, *geom;
  };
  for (const Spec& s : {Spec{&dots, "dots.vert", "dots.frag", ""}, Spec{&lines, "lines.vert", "lines.frag", "lines.geom"},
                        Spec{&mesh, "mesh.vert", "mesh.frag", ""}, Spec{&overlay, "overlay.vert", "overlay.frag", ""}}) {
    auto p = Program::build(s.vert, s.frag, s.geom);
    if (!p) return p.error();
    *s.out = std::move(p.value());
  }

  // The curvature colour map as a 256 × 1 texture, u = 0 flat.
  std::vector<core::Rgb> ramp(kColormapSize);
  for (int i = 0; i < kColormapSize; ++i) ramp[i] = curvatureColor(static_cast<float>(i) / (kColormapSize - 1));
  glGenTextures(1, &colormap.id);
  glBindTexture(GL_TEXTURE_2D, colormap.id);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, kColormapSize, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, ramp.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  glGenTextures(1, &fontAtlas.id);
  glBindTexture(GL_TEXTURE_2D, fontAtlas.id);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, font.atlasWidth(), font.atlasHeight(), 0, GL_RED, GL_UNSIGNED_BYTE,
               font.atlas().data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);  // glyphs sit on whole pixels
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenTextures(1, &labelPaletteTex.id);
  glGenTextures(1, &supervoxelPaletteTex.id);
  cloud.ensure(6);
  paths.ensure(2);
  markers.ensure(2);
  overlayVa.ensure(1);
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) return core::makeError("renderer set-up failed: " + detail::glErrorName(err));
  return {};
}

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
  outlines.valid = frames.valid = false;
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

core::Status Renderer::Impl::ensureFramebuffer(int w, int h) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (w <= 0 || h <= 0 || w > maxSize || h > maxSize)
    return core::makeError("render size " + std::to_string(w) + "x" + std::to_string(h) + " is outside 1.." +
                           std::to_string(maxSize) + " pixels");
  if (fbo && w == fbWidth && h == fbHeight) return {};
  destroyFramebuffer();
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(1, &colorRb);
  glBindRenderbuffer(GL_RENDERBUFFER, colorRb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);  // no MSAA: goldens must not depend on a resolve
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorRb);
  glGenRenderbuffers(1, &depthRb);
  glBindRenderbuffer(GL_RENDERBUFFER, depthRb);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    destroyFramebuffer();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return core::makeError("the render framebuffer is incomplete (status " + std::to_string(status) + ")");
  }
  fbWidth = w;
  fbHeight = h;
  return {};
}

void Renderer::Impl::updateLayers(const ViewOptions& view) {
  const core::Cloud* c = scene.cloud.get();
  const core::Segmentation* seg = hasSegmentation ? scene.segmentation.get() : nullptr;
  const segment::SupervoxelGraph* g = hasSupervoxels ? scene.supervoxels.get() : nullptr;
  auto upload = [&](Layer& layer, const auto& set, float key) {
    counts.bytes += uploadColored(layer.va, set.positions, set.colors);
    layer.valid = true;
    layer.key = key;
    ++counts.layers;
  };
  if (view.outlines && seg && !outlines.valid) upload(outlines, outlinePoints(*c, *seg), 0.0f);
  if (view.frames && seg && !frames.valid) upload(frames, planeFrames(*c, *seg), 0.0f);
  if (view.supervoxelGraph && g && !centroids.valid) upload(centroids, supervoxelCentroids(*g), 0.0f);
  if (view.supervoxelGraph && g && !adjacency.valid) upload(adjacency, supervoxelAdjacency(*g), 0.0f);
  if (view.normals && g && (!normals.valid || normals.key != view.normalLengthM))
    upload(normals, normalLines(*g, view.normalLengthM), view.normalLengthM);
}

void Renderer::Impl::buildOverlay(const ViewOptions& view, int h,
                                  std::array<std::vector<OverlayVertex>, kBatches>& out) const {
  if (!view.legend) return;
  const Rgba kBox{12, 14, 18, 190}, kText{236, 238, 242, 255}, kDim{170, 174, 182, 255};
  const float pad = 10.0f, lh = font.lineHeight() + 4.0f, sw = 12.0f;
  std::vector<detail::GlyphQuad> glyphs;
  auto text = [&](float x, float y, const std::string& s, Rgba c) {
    glyphs.clear();
    font.layout(x, y, s, &glyphs);
    for (const auto& q : glyphs) addQuad(out[kBatchText], q.x0, q.y0, q.x1, q.y1, c, q.u0, q.v0, q.u1, q.v1);
  };
  const core::Segmentation* seg = hasSegmentation ? scene.segmentation.get() : nullptr;
  const float x0 = 12.0f, y0 = 12.0f;

  if (view.color == ColorMode::Curvature) {
    const float maxK = view.curvatureMaxPerM > 0.0f ? view.curvatureMaxPerM : autoCurvatureMax;
    const std::string title = "curvature, 1/m  (lighter = flatter)";
    const float barW = std::max(220.0f, font.width(title)), barH = 14.0f;
    const float boxW = barW + 2 * pad, boxH = pad + lh + barH + 6.0f + lh + pad - 4.0f;
    const float bx = x0, by = static_cast<float>(h) - 12.0f - boxH;
    addQuad(out[kBatchSolid], bx, by, bx + boxW, by + boxH, kBox);
    text(bx + pad, by + pad, title, kText);
    const float barY = by + pad + lh;
    addQuad(out[kBatchColorbar], bx + pad, barY, bx + pad + barW, barY + barH, Rgba{255, 255, 255, 255}, 0, 0, 1, 1);
    const float tickY = barY + barH + 4.0f;
    // Curvatures above the top are drawn in its colour: the label says so.
    const std::string mid = formatNumber(maxK / 2), hi = formatNumber(maxK) + " and up";
    text(bx + pad, tickY, "0", kDim);
    text(bx + pad + barW / 2 - font.width(mid) / 2, tickY, mid, kDim);
    text(bx + pad + barW - font.width(hi), tickY, hi, kDim);
    return;
  }

  std::vector<std::pair<std::string, LegendEntry>> rows;  // text, swatch
  if (view.color == ColorMode::Labels) {
    if (seg)
      for (auto& e : labelLegend(*seg, 8)) rows.push_back({e.text, e});
    else
      rows.push_back({"no surfaces: detection has not run", LegendEntry{{}, false, false, {}}});
  } else if (view.color == ColorMode::Supervoxels) {
    if (hasSupervoxels) {
      const auto& g = *scene.supervoxels;
      rows.push_back({std::to_string(g.size()) + " supervoxels, " + std::to_string(g.edgeCount()) + " adjacencies",
                       LegendEntry{{}, false, false, {}}});
    } else {
      rows.push_back({"no supervoxels: detection has not run", LegendEntry{{}, false, false, {}}});
    }
  } else {
    const core::Cloud* c = scene.cloud.get();
    std::string s = std::to_string(validIndex.size()) + " points";
    if (c && c->organized()) s += " (" + std::to_string(c->width) + "x" + std::to_string(c->height) + ")";
    rows.push_back({s, LegendEntry{{}, false, false, {}}});
  }
  float textW = 0.0f;
  for (const auto& [s, e] : rows) textW = std::max(textW, font.width(s) + (e.swatch ? sw + 8.0f : 0.0f));
  const float boxW = textW + 2 * pad, boxH = 2 * pad + lh * static_cast<float>(rows.size()) - 4.0f;
  addQuad(out[kBatchSolid], x0, y0, x0 + boxW, y0 + boxH, kBox);
  float y = y0 + pad;
  for (const auto& [s, e] : rows) {
    float x = x0 + pad;
    if (e.swatch) {
      const float sy = y + (font.lineHeight() - sw) / 2.0f;
      const Rgba c{e.color.r, e.color.g, e.color.b, 255};
      addQuad(out[e.curved ? kBatchHatched : kBatchSolid], x, sy, x + sw, sy + sw, c);
      x += sw + 8.0f;
    }
    text(x, y, s, kText);
    y += lh;
  }
}

void Renderer::Impl::drawOverlay(const ViewOptions& view, int w, int h) {
  std::array<std::vector<OverlayVertex>, kBatches> batches;
  buildOverlay(view, h, batches);
  std::vector<OverlayVertex> all;
  std::array<GLsizei, kBatches + 1> offsets{};
  for (int b = 0; b < kBatches; ++b) {
    offsets[b] = static_cast<GLsizei>(all.size());
    all.insert(all.end(), batches[b].begin(), batches[b].end());
  }
  offsets[kBatches] = static_cast<GLsizei>(all.size());
  if (all.empty()) return;
  glBindVertexArray(overlayVa.vao);
  if (all != overlayVertices) {  // the legend changes with the data or the size, not every frame
    overlayVa.buffers[0].upload(GL_ARRAY_BUFFER, all.data(), all.size() * sizeof(OverlayVertex));
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(OverlayVertex),
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, u)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(OverlayVertex),
                          reinterpret_cast<const void*>(offsetof(OverlayVertex, r)));
    overlayVertices = std::move(all);
  }
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  overlay.use();
  glUniform2f(overlay.uniform("uViewport"), static_cast<float>(w), static_cast<float>(h));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, fontAtlas.id);
  glUniform1i(overlay.uniform("uFont"), 0);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, colormap.id);
  glUniform1i(overlay.uniform("uColormap"), 1);
  for (int b = 0; b < kBatches; ++b) {
    if (offsets[b + 1] == offsets[b]) continue;
    glUniform1i(overlay.uniform("uMode"), kBatchShaderMode[b]);
    glDrawArrays(GL_TRIANGLES, offsets[b], offsets[b + 1] - offsets[b]);
  }
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glBindVertexArray(0);
}

Renderer::Renderer() : impl_(std::make_unique<Impl>()) {}
Renderer::~Renderer() {
  if (impl_) impl_->destroyFramebuffer();
}

core::Result<std::unique_ptr<Renderer>> Renderer::create(GlProcLoader load) {
  if (!load) return core::makeError("no OpenGL loader given");
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(load));
  if (version == 0) return core::makeError("OpenGL could not be loaded (is a context current on this thread?)");
  if (GLAD_VERSION_MAJOR(version) < 3 || (GLAD_VERSION_MAJOR(version) == 3 && GLAD_VERSION_MINOR(version) < 3))
    return core::makeError("OpenGL " + std::to_string(GLAD_VERSION_MAJOR(version)) + "." +
                           std::to_string(GLAD_VERSION_MINOR(version)) + " found; arsurf needs 3.3 core or newer");
  std::unique_ptr<Renderer> r(new Renderer());
  if (auto s = r->impl_->init(); !s) return s.error();
  return r;
}

void Renderer::setScene(const Scene& scene) { impl_->scene = scene; }
const Scene& Renderer::scene() const { return impl_->scene; }
Renderer::UploadCounts Renderer::uploads() const { return impl_->counts; }

std::string Renderer::glRenderer() const {
  const auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  return str(GL_RENDERER) + "; OpenGL " + str(GL_VERSION);
}

core::Status Renderer::draw(const Camera& camera, const ViewOptions& view, int width, int height) {
  Impl& m = *impl_;
  while (glGetError() != GL_NO_ERROR) {
  }  // errors of whoever used the context before are not ours
  if (auto s = m.ensureFramebuffer(width, height); !s) return s;
  m.sync();
  m.updateLayers(view);

  glBindFramebuffer(GL_FRAMEBUFFER, m.fbo);
  glViewport(0, 0, width, height);
  glClearColor(view.background.r / 255.0f, view.background.g / 255.0f, view.background.b / 255.0f, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_PROGRAM_POINT_SIZE);

  // Near and far planes hug the cloud's bounding sphere (and the overlays near it) for depth precision.
  const float dist = (camera.eye() - m.center).norm();
  const float farM = dist + 1.5f * m.radius + 1.0f;
  const float nearM = std::max({0.01f, dist - 1.5f * m.radius, farM / 5000.0f});
  const Eigen::Matrix4f vp =
      camera.projection(static_cast<float>(width) / static_cast<float>(height), nearM, farM) * camera.view();
  const Eigen::Vector2f viewport(static_cast<float>(width), static_cast<float>(height));

  if (view.points && m.cloud.count > 0) {
    // Level of detail: a uniform sample of the points, enlarged so that the surfaces stay closed.
    const GLsizei drawn = view.maxPoints > 0 ? std::min<GLsizei>(m.cloud.count, static_cast<GLsizei>(view.maxPoints))
                                             : m.cloud.count;
    const float enlarge = std::min(2.0f, std::sqrt(static_cast<float>(m.cloud.count) / static_cast<float>(drawn)));
    const Program& p = m.cloudPrograms[static_cast<int>(view.color)];
    p.use();
    setMatrix(p, "uViewProjection", vp);
    glUniform1f(p.uniform("uPointSize"), view.pointSizePx * enlarge);
    glUniform1f(p.uniform("uCurvatureMax"),
                view.curvatureMaxPerM > 0.0f ? view.curvatureMaxPerM : m.autoCurvatureMax);
    const auto lit = static_cast<GLsizei>(std::min(view.highlight.size(), kMaxHighlights));
    if (lit > 0) glUniform1uiv(p.uniform("uHighlight"), lit, view.highlight.data());
    glUniform1i(p.uniform("uHighlightCount"), lit);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, m.labelPaletteTex.id);
    glUniform1i(p.uniform("uLabelPalette"), 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, m.supervoxelPaletteTex.id);
    glUniform1i(p.uniform("uSupervoxelPalette"), 1);
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, m.colormap.id);
    glUniform1i(p.uniform("uColormap"), 2);
    // Attributes the scene lacks read these constants (generic attribute values are context state).
    if (!m.hasRgb) glVertexAttrib3f(1, 0.72f, 0.72f, 0.72f);
    if (!m.hasSegmentation) {
      glVertexAttribI4ui(2, 0, 0, 0, 0);
      glVertexAttrib1f(3, std::numeric_limits<float>::quiet_NaN());
    }
    if (!m.hasSupervoxels) glVertexAttribI4i(4, -1, 0, 0, 0);
    if (drawn < m.cloud.count) {
      m.ensureLod(drawn);
      glBindVertexArray(m.cloud.vao);
      glDrawElements(GL_POINTS, drawn, GL_UNSIGNED_INT, nullptr);
    } else {
      glBindVertexArray(m.cloud.vao);
      glDrawArrays(GL_POINTS, 0, drawn);
    }
  }

  auto drawDots = [&](const VertexArray& va, float sizePx, float rim, GLint first = 0, GLsizei count = -1) {
    if (va.count == 0) return;
    m.dots.use();
    setMatrix(m.dots, "uViewProjection", vp);
    glUniform1f(m.dots.uniform("uPointSize"), sizePx);
    glUniform1f(m.dots.uniform("uRim"), rim);
    glUniform1f(m.dots.uniform("uDepthBias"), kDepthBias);
    glBindVertexArray(va.vao);
    glDrawArrays(GL_POINTS, first, count < 0 ? va.count : count);
  };
  auto drawLines = [&](const VertexArray& va, float widthPx, float bias, GLint first = 0, GLsizei count = -1) {
    if (va.count == 0) return;
    m.lines.use();
    setMatrix(m.lines, "uViewProjection", vp);
    glUniform2f(m.lines.uniform("uViewport"), viewport.x(), viewport.y());
    glUniform1f(m.lines.uniform("uWidth"), widthPx);
    glUniform1f(m.lines.uniform("uDepthBias"), bias);
    glBindVertexArray(va.vao);
    glDrawArrays(GL_LINES, first, count < 0 ? va.count : count);
  };

  if (view.outlines && m.outlines.valid) drawDots(m.outlines.va, view.pointSizePx + 1.5f, 0.0f);
  if (view.supervoxelGraph && m.adjacency.valid) drawLines(m.adjacency.va, 1.0f, kDepthBias);
  if (view.supervoxelGraph && m.centroids.valid) drawDots(m.centroids.va, 5.0f, 0.35f);
  if (view.normals && m.normals.valid) drawLines(m.normals.va, view.lineWidthPx, kDepthBias);
  if (view.frames && m.frames.valid) drawLines(m.frames.va, 3.0f, 2 * kDepthBias);

  if (view.overlays && m.scene.overlays) {
    const Eigen::Vector3f forward = (camera.target() - camera.eye()).normalized();
    const Eigen::Vector3f right = forward.cross(camera.up()).normalized();
    const Eigen::Vector3f camUp = right.cross(forward);
    const Eigen::Vector3f light = (-forward + 0.6f * camUp - 0.4f * right).normalized();
    for (const ModelInstance& inst : m.scene.overlays->models) {
      if (!inst.model) continue;
      const Impl::GpuModel& g = m.gpuModel(inst.model);
      m.mesh.use();
      setMatrix(m.mesh, "uViewProjection", vp);
      glUniform3fv(m.mesh.uniform("uEye"), 1, camera.eye().data());
      glUniform3fv(m.mesh.uniform("uLightDir"), 1, light.data());
      glUniform1i(m.mesh.uniform("uTexture"), 0);
      for (const Impl::GpuPart& part : g.parts) {
        const Eigen::Matrix4f model = inst.pose * part.transform;
        const Eigen::Matrix3f normalMatrix = model.topLeftCorner<3, 3>().inverse().transpose();
        setMatrix(m.mesh, "uModel", model);
        glUniformMatrix3fv(m.mesh.uniform("uNormalMatrix"), 1, GL_FALSE, normalMatrix.data());
        core::Material mat;
        if (part.material >= 0 && static_cast<std::size_t>(part.material) < inst.model->materials.size())
          mat = inst.model->materials[static_cast<std::size_t>(part.material)];
        const bool textured = part.hasUvs && mat.texture >= 0 &&
                              static_cast<std::size_t>(mat.texture) < g.textures.size();
        glUniform4fv(m.mesh.uniform("uBaseColor"), 1, mat.baseColor.data());
        glUniform1i(m.mesh.uniform("uHasTexture"), textured ? 1 : 0);
        glUniform1i(m.mesh.uniform("uHasNormals"), part.hasNormals ? 1 : 0);
        glUniform1i(m.mesh.uniform("uUnlit"), mat.unlit ? 1 : 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, textured ? g.textures[static_cast<std::size_t>(mat.texture)].id : 0);
        if (!part.hasNormals) glVertexAttrib3f(1, 0.0f, 1.0f, 0.0f);
        if (!part.hasUvs) glVertexAttrib2f(2, 0.0f, 0.0f);
        glBindVertexArray(part.va.vao);
        glDrawElements(GL_TRIANGLES, part.indexCount, GL_UNSIGNED_INT, nullptr);
      }
    }
    for (const Impl::PathRange& r : m.pathRanges) drawLines(m.paths, r.widthPx, 3 * kDepthBias, r.first, r.count);
    for (std::size_t i = 0; i < m.markerList.size(); ++i)
      drawDots(m.markers, m.markerList[i].sizePx, 0.25f, static_cast<GLint>(i), 1);
  }

  m.drawOverlay(view, width, height);
  glBindVertexArray(0);
  glUseProgram(0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR) return core::makeError("drawing failed: " + detail::glErrorName(err));
  return {};
}

namespace {
// Reads the bound read framebuffer's w × h pixels into an opaque image, top row first (GL's rows start at the
// bottom).
core::Image readBound(int w, int h) {
  core::Image img(static_cast<std::uint32_t>(std::max(w, 0)), static_cast<std::uint32_t>(std::max(h, 0)));
  if (img.empty()) return img;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glFinish();
  std::vector<std::uint8_t> raw(img.rgba.size());
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  const std::size_t row = std::size_t(w) * 4;
  for (int y = 0; y < h; ++y)
    std::copy_n(raw.data() + std::size_t(h - 1 - y) * row, row, img.rgba.data() + std::size_t(y) * row);
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;  // the picture is opaque
  return img;
}
}  // namespace

core::Image Renderer::readPixels() const {
  const Impl& m = *impl_;
  if (!m.fbo) return {};
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  core::Image img = readBound(m.fbWidth, m.fbHeight);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return img;
}

core::Image Renderer::readWindow(int w, int h) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  GLboolean doubleBuffered = GL_FALSE;  // a window's back buffer; OSMesa's single buffer is the front one
  glGetBooleanv(GL_DOUBLEBUFFER, &doubleBuffered);
  glReadBuffer(doubleBuffered ? GL_BACK : GL_FRONT);
  return readBound(w, h);
}

void Renderer::blitTo(unsigned framebuffer, int x, int y, int w, int h) const {
  const Impl& m = *impl_;
  if (!m.fbo) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, m.fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  glBlitFramebuffer(0, 0, m.fbWidth, m.fbHeight, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace arsurf::render
