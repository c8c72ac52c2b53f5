#include "engine/render/gl_backend.h"

#include <cstdlib>

#include "engine/io/input_error.h"

namespace avt {

GlBackend requested_gl_backend() {
  const char* text = std::getenv("AVT_GL");
  if (!text || !*text) return GlBackend::Egl;
  const std::string value = text;
  if (value == "egl") return GlBackend::Egl;
  if (value == "osmesa") return GlBackend::OsMesa;
  throw InputError("environment", "AVT_GL", "must be \"egl\" or \"osmesa\", not \"" + value + "\"");
}

int requested_egl_device() {
  const char* text = std::getenv("AVT_EGL_DEVICE");
  if (!text || !*text) return -1;
  char* end = nullptr;
  const long index = std::strtol(text, &end, 10);
  if (*end != '\0' || index < 0 || index > 1024)
    throw InputError("environment", "AVT_EGL_DEVICE",
                     "must be an EGL device index (0, 1, ...), not \"" + std::string(text) + "\"");
  return static_cast<int>(index);
}

const char* to_string(GlBackend backend) { return backend == GlBackend::Egl ? "egl" : "osmesa"; }

}  // namespace avt
