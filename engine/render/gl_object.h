#pragma once
// RAII owner of one GL object name (buffer, vertex array, texture, framebuffer, ...).
#include <utility>

#include "engine/render/gl.h"

namespace avt {

template <void (*Delete)(GLuint)>
class GlObject {
 public:
  GlObject() = default;
  explicit GlObject(GLuint name) : name_(name) {}
  ~GlObject() {
    if (name_) Delete(name_);
  }
  GlObject(GlObject&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    std::swap(name_, other.name_);
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GLuint get() const { return name_; }

 private:
  GLuint name_ = 0;
};

// A fresh name from a glGen* entry point (gl().GenTextures...).
inline GLuint generate_name(void (*gen)(GLsizei, GLuint*)) {
  GLuint name = 0;
  gen(1, &name);
  return name;
}

inline void delete_buffer(GLuint n) { gl().DeleteBuffers(1, &n); }
inline void delete_vertex_array(GLuint n) { gl().DeleteVertexArrays(1, &n); }
inline void delete_texture(GLuint n) { gl().DeleteTextures(1, &n); }
inline void delete_framebuffer(GLuint n) { gl().DeleteFramebuffers(1, &n); }
inline void delete_renderbuffer(GLuint n) { gl().DeleteRenderbuffers(1, &n); }
inline void delete_program(GLuint n) { gl().DeleteProgram(n); }

using GlBuffer = GlObject<delete_buffer>;
using GlVertexArray = GlObject<delete_vertex_array>;
using GlTexture = GlObject<delete_texture>;
using GlFramebuffer = GlObject<delete_framebuffer>;
using GlRenderbuffer = GlObject<delete_renderbuffer>;
using GlProgram = GlObject<delete_program>;

}  // namespace avt
