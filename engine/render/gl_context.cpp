#include "engine/render/gl_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace avt {

namespace {
constexpr int kBackingSize = 16;  // px; real images go to framebuffer objects
}

struct GlContext::Handle {
  OSMesaContext context = nullptr;
  ~Handle() {
    if (context) OSMesaDestroyContext(context);
  }
};

GlContext::GlContext() : handle_(std::make_unique<Handle>()), backing_(kBackingSize * kBackingSize * 4) {
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  handle_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!handle_->context) throw std::runtime_error("OSMesa could not create a GL 3.3 core context");
  make_current();
}

GlContext::~GlContext() = default;

void GlContext::make_current() {
  if (OSMesaGetCurrentContext() == handle_->context) return;
  if (!OSMesaMakeCurrent(handle_->context, backing_.data(), GL_UNSIGNED_BYTE, kBackingSize, kBackingSize))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

}  // namespace avt
