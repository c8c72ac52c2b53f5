// The EGL backend (AVT_GL=egl, the default): a context with no surface on the device
// platform (EGL_EXT_platform_device: a GPU on a cluster node) or Mesa's surfaceless platform
// (llvmpipe here), so no display server is needed. libEGL is opened with dlopen, like OSMesa,
// and the GL table comes from eglGetProcAddress (GLVND's dispatch to whichever vendor owns the
// display).
#include "engine/render/gl.h"
#include "engine/render/gl_backend.h"

// No X11 types in EGL's platform header: its Xlib macros (None, Bool, Status) would leak into
// the files a unity build puts beside this one.
#define EGL_NO_X11 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/render/native_context.h"

namespace avt {

namespace {

// The EGL entry points the backend uses; the extension ones come from eglGetProcAddress.
struct EglFunctions {
  decltype(&::eglGetProcAddress) GetProcAddress = nullptr;
  decltype(&::eglQueryString) QueryString = nullptr;
  decltype(&::eglInitialize) Initialize = nullptr;
  decltype(&::eglBindAPI) BindAPI = nullptr;
  decltype(&::eglChooseConfig) ChooseConfig = nullptr;
  decltype(&::eglCreateContext) CreateContext = nullptr;
  decltype(&::eglDestroyContext) DestroyContext = nullptr;
  decltype(&::eglMakeCurrent) MakeCurrent = nullptr;
  decltype(&::eglGetCurrentContext) GetCurrentContext = nullptr;
  decltype(&::eglGetError) GetError = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
  PFNEGLQUERYDEVICESEXTPROC QueryDevicesEXT = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC QueryDeviceStringEXT = nullptr;
};
EglFunctions egl;

// The one display of the process, initialised by load_egl() and kept until exit (contexts of
// every environment share it; terminating it under a live context would invalidate that one).
EGLDisplay egl_display = EGL_NO_DISPLAY;
EGLConfig egl_config = nullptr;  // EGL_NO_CONFIG_KHR when the display takes configless contexts

constexpr int kMaxDevices = 16;

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t length = std::strlen(name);
  for (const char* at = std::strstr(list, name); at; at = std::strstr(at + 1, name))
    if ((at == list || at[-1] == ' ') && (at[length] == ' ' || at[length] == '\0')) return true;
  return false;
}

std::string error_text(const char* call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(egl.GetError()));
  return std::string(call) + " failed (EGL error " + code + ")";
}

void* open_egl() {
  std::string tried;
  // GLVND's soname first; the unversioned name is libegl-dev's link, for other layouts.
  for (const char* name : {"libEGL.so.1", "libEGL.so"}) {
    if (void* handle = dlopen(name, RTLD_NOW | RTLD_LOCAL)) return handle;
    tried += std::string("; ") + name + ": " + dlerror();
  }
  throw std::runtime_error("cannot open libEGL (apt packages libegl1, libegl-mesa0)" + tried);
}

template <typename Function>
void resolve_egl(void* library, Function& slot, const char* name) {
  slot = reinterpret_cast<Function>(dlsym(library, name));
  if (!slot) throw std::runtime_error(std::string("libEGL has no entry point ") + name);
}

template <typename Function>
void resolve_proc(Function& slot, const char* name) {
  slot = reinterpret_cast<Function>(egl.GetProcAddress(name));
}

// An initialised display, or EGL_NO_DISPLAY.
EGLDisplay initialised(EGLDisplay candidate) {
  if (candidate == EGL_NO_DISPLAY) return EGL_NO_DISPLAY;
  EGLint major = 0, minor = 0;
  return egl.Initialize(candidate, &major, &minor) ? candidate : EGL_NO_DISPLAY;
}

// A hardware device first (the cluster's GPU), then Mesa's surfaceless platform, then any
// device (Mesa's software one): the same code runs on llvmpipe here and a GPU on a node.
EGLDisplay open_display() {
  const char* client = egl.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_platform_base") || !egl.GetPlatformDisplayEXT)
    throw std::runtime_error("this EGL has no EGL_EXT_platform_base, so no headless display");
  std::vector<EGLDeviceEXT> devices(kMaxDevices);
  EGLint device_count = 0;
  const bool listed = has_extension(client, "EGL_EXT_platform_device") && egl.QueryDevicesEXT &&
                      egl.QueryDeviceStringEXT && egl.QueryDevicesEXT(kMaxDevices, devices.data(), &device_count);
  // $AVT_EGL_DEVICE names one device: that one, or the failure (whose notice names it) rather
  // than another device.
  if (const int wanted = requested_egl_device(); wanted >= 0) {
    if (wanted >= device_count)
      throw std::runtime_error("AVT_EGL_DEVICE=" + std::to_string(wanted) + ", but EGL lists " +
                               std::to_string(device_count) + " devices");
    if (EGLDisplay d = initialised(egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[wanted], nullptr)))
      return d;
    throw std::runtime_error("EGL device " + std::to_string(wanted) + " (AVT_EGL_DEVICE) cannot be initialised");
  }
  if (listed) {
    for (EGLint i = 0; i < device_count; ++i) {
      if (has_extension(egl.QueryDeviceStringEXT(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) continue;
      if (EGLDisplay d = initialised(egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr)))
        return d;
    }
  }
  if (has_extension(client, "EGL_MESA_platform_surfaceless"))
    if (EGLDisplay d =
            initialised(egl.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)))
      return d;
  for (EGLint i = 0; i < device_count; ++i)
    if (EGLDisplay d = initialised(egl.GetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr))) return d;
  throw std::runtime_error("no EGL device or surfaceless display could be initialised");
}

// Configless when the display allows it (no surface is ever made); otherwise any config that
// renders desktop GL.
EGLConfig choose_config() {
  const char* extensions = egl.QueryString(egl_display, EGL_EXTENSIONS);
  if (has_extension(extensions, "EGL_KHR_no_config_context") ||
      has_extension(extensions, "EGL_MESA_configless_context"))
    return EGL_NO_CONFIG_KHR;
  const EGLint attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig chosen = nullptr;
  EGLint count = 0;
  if (!egl.ChooseConfig(egl_display, attributes, &chosen, 1, &count) || count < 1)
    throw std::runtime_error("EGL has no config for desktop OpenGL");
  return chosen;
}

// The client API is a per-thread setting (OpenGL ES by default), read by eglCreateContext and
// eglGetCurrentContext: set on every thread that creates or binds a context.
void bind_gl_api() {
  if (!egl.BindAPI(EGL_OPENGL_API)) throw std::runtime_error(error_text("eglBindAPI(EGL_OPENGL_API)"));
}

class EglContext final : public NativeContext {
 public:
  EglContext() {
    bind_gl_api();
    const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = egl.CreateContext(egl_display, egl_config, EGL_NO_CONTEXT, attributes);
    if (context_ == EGL_NO_CONTEXT) throw std::runtime_error(error_text("eglCreateContext (GL 3.3 core)"));
  }
  ~EglContext() override {
    // Released first when current here: EGL frees a context only once no thread has it.
    if (egl.GetCurrentContext() == context_)
      egl.MakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl.DestroyContext(egl_display, context_);
  }

  void make_current() override {
    bind_gl_api();
    if (egl.GetCurrentContext() == context_) return;
    // No surface: the renderer binds its own framebuffer objects (EGL_KHR_surfaceless_context).
    if (!egl.MakeCurrent(egl_display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw std::runtime_error(error_text("eglMakeCurrent") +
                               " (an EGL context is current on one thread at a time: use an environment on the "
                               "thread that made it)");
  }

 private:
  EGLContext context_ = EGL_NO_CONTEXT;
};

}  // namespace

void load_egl() {
  void* library = open_egl();
  resolve_egl(library, egl.GetProcAddress, "eglGetProcAddress");
  resolve_egl(library, egl.QueryString, "eglQueryString");
  resolve_egl(library, egl.Initialize, "eglInitialize");
  resolve_egl(library, egl.BindAPI, "eglBindAPI");
  resolve_egl(library, egl.ChooseConfig, "eglChooseConfig");
  resolve_egl(library, egl.CreateContext, "eglCreateContext");
  resolve_egl(library, egl.DestroyContext, "eglDestroyContext");
  resolve_egl(library, egl.MakeCurrent, "eglMakeCurrent");
  resolve_egl(library, egl.GetCurrentContext, "eglGetCurrentContext");
  resolve_egl(library, egl.GetError, "eglGetError");
  resolve_proc(egl.GetPlatformDisplayEXT, "eglGetPlatformDisplayEXT");
  resolve_proc(egl.QueryDevicesEXT, "eglQueryDevicesEXT");
  resolve_proc(egl.QueryDeviceStringEXT, "eglQueryDeviceStringEXT");
  egl_display = open_display();
  egl_config = choose_config();
  // EGL 1.5 lets eglGetProcAddress answer for core GL functions too.
#define AVT_GL_RESOLVE(Name)                                                                       \
  resolve_proc(detail::gl_functions.Name, "gl" #Name);                                              \
  if (!detail::gl_functions.Name) throw std::runtime_error("EGL has no GL entry point gl" #Name);
  AVT_ENGINE_GL_FUNCTIONS(AVT_GL_RESOLVE)
#undef AVT_GL_RESOLVE
}

std::unique_ptr<NativeContext> create_egl_context() { return std::make_unique<EglContext>(); }

}  // namespace avt
