#include "engine/render/gl_program.h"

#include <stdexcept>
#include <string>

namespace avt {

namespace {

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = gl().CreateShader(kind);
  gl().ShaderSource(shader, 1, &source, nullptr);
  gl().CompileShader(shader);
  GLint ok = 0;
  gl().GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    gl().GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl().DeleteShader(shader);
    throw std::runtime_error(std::string("shader compile failed: ") + log);
  }
  return shader;
}

}  // namespace

GLuint link_program(const char* vertex_source, const char* fragment_source) {
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source);
  const GLuint fragment = compile(GL_FRAGMENT_SHADER, fragment_source);
  const GLuint program = gl().CreateProgram();
  gl().AttachShader(program, vertex);
  gl().AttachShader(program, fragment);
  gl().LinkProgram(program);
  gl().DeleteShader(vertex);
  gl().DeleteShader(fragment);
  GLint ok = 0;
  gl().GetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("shader link failed");
  return program;
}

}  // namespace avt
