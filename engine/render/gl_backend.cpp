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

const char* to_string(GlBackend backend) { return backend == GlBackend::Egl ? "egl" : "osmesa"; }

}  // namespace avt
