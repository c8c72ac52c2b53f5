#include "engine/render/gl_context.h"

#include <atomic>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>

#include "engine/render/gl.h"
#include "engine/render/gl_backend.h"
#include "engine/render/native_context.h"

namespace avt {

namespace detail {
GlFunctions gl_functions;
}

namespace {

// Which library filled the GL table; written once, inside the call_once below.
std::atomic<bool> backend_loaded{false};
GlBackend loaded_backend = GlBackend::Egl;

// A multi-line reason (dlopen's list of names tried) on the notice's one line.
std::string one_line(std::string text) {
  for (char& c : text)
    if (c == '\n') c = ' ';
  return text;
}

// EGL as asked, or OSMesa when asked or when EGL cannot make a context here (no libEGL, no
// device and no surfaceless platform): one notice on stderr, then every context is OSMesa's.
void load_all() {
  const GlBackend requested = requested_gl_backend();  // an InputError for a bad $AVT_GL
  requested_egl_device();                              // and for a bad $AVT_EGL_DEVICE
  if (requested == GlBackend::Egl) {
    try {
      load_egl();
      create_egl_context();  // a probe: a display that initialises may still refuse GL 3.3 core
      loaded_backend = GlBackend::Egl;
      backend_loaded = true;
      return;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "avt: EGL cannot start (%s); rendering through OSMesa instead (AVT_GL=osmesa skips EGL)\n",
                   one_line(e.what()).c_str());
    }
  }
  load_osmesa();
  loaded_backend = GlBackend::OsMesa;
  backend_loaded = true;
}

}  // namespace

void load_gl_functions() {
  // A failed load throws out of call_once, so the next GlContext tries again.
  static std::once_flag loaded;
  std::call_once(loaded, load_all);
}

GlBackend active_gl_backend() { return backend_loaded ? loaded_backend : requested_gl_backend(); }

GlContext::GlContext() {
  load_gl_functions();
  native_ = loaded_backend == GlBackend::Egl ? create_egl_context() : create_osmesa_context();
  make_current();
}

GlContext::~GlContext() = default;

void GlContext::make_current() { native_->make_current(); }

std::string GlContext::renderer() {
  make_current();
  const GLubyte* name = gl().GetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "";
}

}  // namespace avt
