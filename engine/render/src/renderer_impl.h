// The renderer's insides, shared by its three files: renderer.cpp (creation, the framebuffer, the layers and the
// draw path), renderer_sync.cpp (the GPU copy of the scene, re-uploaded part by part when a snapshot changes) and
// renderer_overlay.cpp (the 2-D legend and colour bar drawn over the scene). Private to arsurf_render.
#pragma once

#include "gl_util.h"  // first: glad's gl.h must precede any other GL header

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "arsurf/render/renderer.h"
#include "font.h"

namespace arsurf::render {
namespace detail {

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
             float v0 = 0, float u1 = 1, float v1 = 1);

// Positions and colours into attributes 0 and 1 of `va`; returns the bytes uploaded.
std::size_t uploadColored(VertexArray& va, const std::vector<Eigen::Vector3f>& positions,
                          const std::vector<core::Rgb>& colors);

using Palette = std::vector<std::array<std::uint8_t, 4>>;

// A palette as a texture buffer (RGBA8, texelFetch by index in the shaders); returns the bytes uploaded.
std::size_t uploadPalette(Buffer& buffer, const Texture& texture, const Palette& palette);

void setMatrix(const Program& p, const char* name, const Eigen::Matrix4f& m);

std::string formatNumber(float v);  // "%g"

}  // namespace detail

using detail::Buffer;
using detail::OverlayVertex;
using detail::Program;
using detail::Texture;
using detail::VertexArray;
using detail::kBatches;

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
  detail::Font font{detail::kLegendFontPx};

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

  Layer outlines, polygons, centroids, adjacency, normals, frames;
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

}  // namespace arsurf::render
