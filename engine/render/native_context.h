#pragma once
// Engine-internal: one window-system context (EGL or OSMesa) behind GlContext. The renderer
// draws into framebuffer objects, so neither needs a drawable surface of its own.
#include <memory>
#include <string>

namespace avt {

class NativeContext {
 public:
  virtual ~NativeContext() = default;
  // Binds the context to the calling thread; cheap when it is already current there.
  virtual void make_current() = 0;
};

// Each opens its library (dlopen) and fills the engine's GL table (gl.h) from it. They are
// called at most once per process, by load_gl_functions(); they throw std::runtime_error
// saying what is missing.
void load_egl();
void load_osmesa();

// A GL 3.3 core context of the loaded library; throws std::runtime_error when it cannot.
std::unique_ptr<NativeContext> create_egl_context();
std::unique_ptr<NativeContext> create_osmesa_context();

}  // namespace avt
