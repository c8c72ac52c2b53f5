#include "app/studio/gl/ui_gl_name.h"

namespace avt {

UiGlName make_ui_texture(const UiGl& gl) {
  GLuint name = 0;
  gl.GenTextures(1, &name);
  return UiGlName(gl, name, [](const UiGl& g, GLuint n) { g.DeleteTextures(1, &n); });
}

UiGlName make_ui_buffer(const UiGl& gl) {
  GLuint name = 0;
  gl.GenBuffers(1, &name);
  return UiGlName(gl, name, [](const UiGl& g, GLuint n) { g.DeleteBuffers(1, &n); });
}

UiGlName make_ui_vertex_array(const UiGl& gl) {
  GLuint name = 0;
  gl.GenVertexArrays(1, &name);
  return UiGlName(gl, name, [](const UiGl& g, GLuint n) { g.DeleteVertexArrays(1, &n); });
}

UiGlName make_ui_program(const UiGl& gl, GLuint program) {
  return UiGlName(gl, program, [](const UiGl& g, GLuint n) { g.DeleteProgram(n); });
}

}  // namespace avt
