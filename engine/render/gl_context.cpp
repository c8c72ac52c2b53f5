#include "engine/render/gl_context.h"

// gl.h first: it asks <GL/glext.h> for the prototypes its table's types are taken from, and
// <GL/osmesa.h> includes <GL/gl.h> without that request.
#include "engine/render/gl.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace avt {

namespace detail {
GlFunctions gl_functions;
}

namespace {

constexpr int kBackingSize = 16;  // px; real images go to framebuffer objects

// The OSMesa entry points the context uses, from the same opened library as the GL table.
struct OsMesaFunctions {
  decltype(&::OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&::OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaGetCurrentContext) GetCurrentContext = nullptr;
};
OsMesaFunctions osmesa;

// Debian's soname first; the unversioned name is the -dev package's link, for other layouts.
void* open_osmesa() {
  std::string tried;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    // A process that links OSMesa already (the studio's UI context) gets that same copy back:
    // the loader keeps one library per soname.
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    tried += std::string("\n  ") + name + ": " + dlerror();
  }
  throw std::runtime_error("cannot open OSMesa, the offscreen OpenGL the renderer needs (apt package libosmesa6):" +
                           tried);
}

template <typename Function>
void resolve(void* library, Function& slot, const std::string& name) {
  slot = reinterpret_cast<Function>(dlsym(library, name.c_str()));
  if (!slot) throw std::runtime_error("OSMesa has no entry point " + name);
}

void load_all() {
  void* library = open_osmesa();
#define AVT_GL_RESOLVE(Name) resolve(library, detail::gl_functions.Name, "gl" #Name);
  AVT_ENGINE_GL_FUNCTIONS(AVT_GL_RESOLVE)
#undef AVT_GL_RESOLVE
  resolve(library, osmesa.CreateContextAttribs, "OSMesaCreateContextAttribs");
  resolve(library, osmesa.DestroyContext, "OSMesaDestroyContext");
  resolve(library, osmesa.MakeCurrent, "OSMesaMakeCurrent");
  resolve(library, osmesa.GetCurrentContext, "OSMesaGetCurrentContext");
}

}  // namespace

void load_gl_functions() {
  // A failed load throws out of call_once, so the next GlContext tries again.
  static std::once_flag loaded;
  std::call_once(loaded, load_all);
}

struct GlContext::Handle {
  OSMesaContext context = nullptr;
  ~Handle() {
    if (context) osmesa.DestroyContext(context);
  }
};

GlContext::GlContext() : handle_(std::make_unique<Handle>()), backing_(kBackingSize * kBackingSize * 4) {
  load_gl_functions();
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  handle_->context = osmesa.CreateContextAttribs(attributes, nullptr);
  if (!handle_->context) throw std::runtime_error("OSMesa could not create a GL 3.3 core context");
  make_current();
}

GlContext::~GlContext() = default;

void GlContext::make_current() {
  if (osmesa.GetCurrentContext() == handle_->context) return;
  if (!osmesa.MakeCurrent(handle_->context, backing_.data(), GL_UNSIGNED_BYTE, kBackingSize, kBackingSize))
    throw std::runtime_error("OSMesaMakeCurrent failed");
}

}  // namespace avt
