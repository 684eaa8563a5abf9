// Renderer: the GPU copy of one Scene, re-uploaded part by part when a snapshot changes, and one draw path shared by
// every context (window or off screen). Three tiers of change (Polyscope's): render-only values are uniforms, a view
// change picks another program or skips a layer, a data change (a new snapshot) re-uploads that part alone. This
// file: creation, the framebuffer, the CPU layers and the draw path; the uploads are in renderer_sync.cpp, the 2-D
// legend in renderer_overlay.cpp (the three share renderer_impl.h).
#include "renderer_impl.h"  // first: it includes glad's gl.h

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "arsurf/render/layers.h"
#include "arsurf/render/palette.h"

namespace arsurf::render {

using detail::kColormapSize;
using detail::kDepthBias;
using detail::setMatrix;

namespace detail {

void setMatrix(const Program& p, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(p.uniform(name), 1, GL_FALSE, m.data());  // Eigen is column-major, as GL expects
}

}  // namespace detail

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
  if (view.outlines && seg && !polygons.valid) upload(polygons, boundaryLines(*seg), 0.0f);
  if (view.frames && seg && !frames.valid) upload(frames, planeFrames(*c, *seg), 0.0f);
  if (view.supervoxelGraph && g && !centroids.valid) upload(centroids, supervoxelCentroids(*g), 0.0f);
  if (view.supervoxelGraph && g && !adjacency.valid) upload(adjacency, supervoxelAdjacency(*g), 0.0f);
  if (view.normals && g && (!normals.valid || normals.key != view.normalLengthM))
    upload(normals, normalLines(*g, view.normalLengthM), view.normalLengthM);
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
  if (view.outlines && m.polygons.valid) drawLines(m.polygons.va, 2.5f, 2 * kDepthBias);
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
