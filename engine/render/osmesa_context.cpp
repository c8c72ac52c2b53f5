// The OSMesa backend (AVT_GL=osmesa, or the fallback when EGL cannot start): Mesa's
// offscreen library, llvmpipe behind it. Removed from Mesa in 25.1, kept while Debian ships it.

// gl.h first: it asks <GL/glext.h> for the prototypes its table's types are taken from, and
// <GL/osmesa.h> includes <GL/gl.h> without that request.
#include "engine/render/gl.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/render/native_context.h"

namespace avt {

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
void resolve_osmesa(void* library, Function& slot, const std::string& name) {
  slot = reinterpret_cast<Function>(dlsym(library, name.c_str()));
  if (!slot) throw std::runtime_error("OSMesa has no entry point " + name);
}

class OsMesaContext final : public NativeContext {
 public:
  OsMesaContext() : backing_(kBackingSize * kBackingSize * 4) {
    const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                              OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                              OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
    context_ = osmesa.CreateContextAttribs(attributes, nullptr);
    if (!context_) throw std::runtime_error("OSMesa could not create a GL 3.3 core context");
  }
  ~OsMesaContext() override {
    // Released first when current here, so no thread is left with a destroyed context.
    if (osmesa.GetCurrentContext() == context_) osmesa.MakeCurrent(nullptr, nullptr, 0, 0, 0);
    osmesa.DestroyContext(context_);
  }

  void make_current() override {
    if (osmesa.GetCurrentContext() == context_) return;
    if (!osmesa.MakeCurrent(context_, backing_.data(), GL_UNSIGNED_BYTE, kBackingSize, kBackingSize))
      throw std::runtime_error("OSMesaMakeCurrent failed");
  }

 private:
  OSMesaContext context_ = nullptr;
  std::vector<unsigned char> backing_;  // OSMesa's own (unused) framebuffer; we draw to FBOs
};

}  // namespace

void load_osmesa() {
  void* library = open_osmesa();
#define AVT_GL_RESOLVE(Name) resolve_osmesa(library, detail::gl_functions.Name, "gl" #Name);
  AVT_ENGINE_GL_FUNCTIONS(AVT_GL_RESOLVE)
#undef AVT_GL_RESOLVE
  resolve_osmesa(library, osmesa.CreateContextAttribs, "OSMesaCreateContextAttribs");
  resolve_osmesa(library, osmesa.DestroyContext, "OSMesaDestroyContext");
  resolve_osmesa(library, osmesa.MakeCurrent, "OSMesaMakeCurrent");
  resolve_osmesa(library, osmesa.GetCurrentContext, "OSMesaGetCurrentContext");
}

std::unique_ptr<NativeContext> create_osmesa_context() { return std::make_unique<OsMesaContext>(); }

}  // namespace avt
