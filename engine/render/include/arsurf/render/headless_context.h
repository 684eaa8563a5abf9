// HeadlessContext: an off-screen OpenGL 3.3+ core context (OSMesa, software) for the command line and the tests.
#pragma once

#include <memory>

#include "arsurf/core/result.h"
#include "arsurf/render/renderer.h"

namespace arsurf::render {

class HeadlessContext {
 public:
  // Creates a core-profile context with a width × height RGBA window-system framebuffer and makes it current on this
  // thread. Fails with a message when OSMesa cannot give a 3.3 core context.
  static core::Result<std::unique_ptr<HeadlessContext>> create(int width, int height);
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  void makeCurrent();
  // The loader to hand to Renderer::create.
  static GlProcLoader procLoader();

 private:
  HeadlessContext() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace arsurf::render
