#include "app/studio/gl/ui_gl.h"

#include <stdexcept>
#include <string>

namespace avt {

UiGl load_ui_gl(const GlProcResolver& resolve) {
  UiGl gl;
  // Each entry is looked up by its GL name; a missing one means the context is too old.
#define AVT_UI_GL_LOAD(type, name)                                                        \
  gl.name = reinterpret_cast<type>(resolve("gl" #name));                                  \
  if (!gl.name) throw std::runtime_error("the UI's GL context lacks gl" #name " (needs GL 3.3)");
  AVT_UI_GL_FUNCTIONS(AVT_UI_GL_LOAD)
#undef AVT_UI_GL_LOAD
  return gl;
}

}  // namespace avt
