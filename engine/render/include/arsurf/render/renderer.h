// Renderer: draws a Scene through a Camera into its own framebuffer, in whatever OpenGL 3.3+ core context is current
// — a GLFW window's or a headless OSMesa one; only the context differs, every line of drawing code is shared.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "arsurf/core/image.h"
#include "arsurf/core/result.h"
#include "arsurf/render/camera.h"
#include "arsurf/render/scene.h"
#include "arsurf/render/view.h"

namespace arsurf::render {

// The context's function lookup (glfwGetProcAddress, OSMesaGetProcAddress, …).
using GlProcLoader = void* (*)(const char* name);

class Renderer {
 public:
  // What was sent to the GPU, counted from creation: tests check that a second draw of the same scene, a view
  // change or a moved camera upload nothing, and that a new segmentation uploads the labels but not the points.
  struct UploadCounts {
    int positions = 0;    // the cloud's points (and its RGB, uploaded with them)
    int labels = 0;       // labels, curvature and the label palette
    int supervoxels = 0;  // per-point supervoxel index and palette
    int layers = 0;       // a layer's geometry (outline, graph, normals, frames)
    int overlays = 0;     // paths and markers
    int models = 0;       // a model's meshes and textures
    std::uint64_t bytes = 0;
    bool operator==(const UploadCounts&) const = default;
  };

  // Loads GL through `load` (the context must be current on this thread), checks for 3.3 core, compiles the
  // shaders. GL function pointers are process-wide: create renderers of one context family at a time.
  static core::Result<std::unique_ptr<Renderer>> create(GlProcLoader load);
  ~Renderer();  // frees its GL objects; its context must still be current
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Takes the snapshots to draw. Nothing is uploaded here; draw() uploads the parts whose pointers changed.
  void setScene(const Scene& scene);
  const Scene& scene() const;

  // Draws into the renderer's framebuffer of width × height pixels (resized when the size changes). Errors: a size
  // of zero or over the GL limit, or a GL error while drawing (named).
  core::Status draw(const Camera& camera, const ViewOptions& view, int width, int height);

  // The last frame: RGBA8, top row first.
  core::Image readPixels() const;
  // Copies the last frame into `framebuffer` (0 = the window's) at (x, y), w × h pixels.
  void blitTo(unsigned framebuffer, int x, int y, int w, int h) const;
  // The current context's own framebuffer (the window's back buffer, or OSMesa's), w × h pixels from the
  // bottom-left corner, as an image top row first: the whole window with whatever was drawn over the scene.
  static core::Image readWindow(int w, int h);

  UploadCounts uploads() const;
  std::string glRenderer() const;  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits); 4.5 …"

 private:
  Renderer();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace arsurf::render
