// The one file that includes GL/osmesa.h: an OSMesa core-profile context drawing into memory.
#include "arsurf/render/headless_context.h"

#include <GL/osmesa.h>

#include <string>
#include <vector>

#include "arsurf/core/limits.h"

namespace arsurf::render {

struct HeadlessContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
  int width = 0, height = 0;
};

core::Result<std::unique_ptr<HeadlessContext>> HeadlessContext::create(int width, int height) {
  using namespace core::limits;
  if (width <= 0 || height <= 0 || width > kMaxPictureSide || height > kMaxPictureSide ||
      std::uint64_t(width) * std::uint64_t(height) > kMaxPicturePixels)
    return core::makeError("off-screen size " + std::to_string(width) + "x" + std::to_string(height) +
                           " is outside 1.." + std::to_string(kMaxPictureSide) + " pixels a side, " +
                           std::to_string(kMaxPicturePixels) + " in all");
  const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  std::unique_ptr<HeadlessContext> ctx(new HeadlessContext);
  ctx->impl_ = std::make_unique<Impl>();
  ctx->impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!ctx->impl_->context)
    return core::makeError("OSMesa could not create an OpenGL 3.3 core context (is libosmesa6 from Mesa >= 12 "
                           "installed?)");
  ctx->impl_->width = width;
  ctx->impl_->height = height;
  ctx->impl_->buffer.assign(std::size_t(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(ctx->impl_->context, ctx->impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    return core::makeError("OSMesa could not make its context current");
  return ctx;
}

HeadlessContext::~HeadlessContext() {
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

void HeadlessContext::makeCurrent() {
  OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height);
}

GlProcLoader HeadlessContext::procLoader() {
  return [](const char* name) -> void* { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); };
}

}  // namespace arsurf::render
