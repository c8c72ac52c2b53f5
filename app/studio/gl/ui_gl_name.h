#pragma once
// RAII owner of one GL object name created through a UiGl table (texture, buffer, vertex
// array, program); it is deleted through the same table, in the context that made it.
#include <utility>

#include "app/studio/gl/ui_gl.h"

namespace avt {

class UiGlName {
 public:
  using Deleter = void (*)(const UiGl& gl, GLuint name);

  UiGlName() = default;
  UiGlName(const UiGl& gl, GLuint name, Deleter deleter) : gl_(&gl), name_(name), deleter_(deleter) {}
  ~UiGlName() { reset(); }
  UiGlName(UiGlName&& other) noexcept
      : gl_(other.gl_), name_(std::exchange(other.name_, 0)), deleter_(other.deleter_) {}
  UiGlName& operator=(UiGlName&& other) noexcept {
    std::swap(gl_, other.gl_);
    std::swap(name_, other.name_);
    std::swap(deleter_, other.deleter_);
    return *this;
  }
  UiGlName(const UiGlName&) = delete;
  UiGlName& operator=(const UiGlName&) = delete;

  GLuint get() const { return name_; }
  void reset() {
    if (name_) deleter_(*gl_, name_);
    name_ = 0;
  }

 private:
  const UiGl* gl_ = nullptr;
  GLuint name_ = 0;
  Deleter deleter_ = nullptr;
};

// Creators for each kind of name, paired with the matching deleter.
UiGlName make_ui_texture(const UiGl& gl);
UiGlName make_ui_buffer(const UiGl& gl);
UiGlName make_ui_vertex_array(const UiGl& gl);
UiGlName make_ui_program(const UiGl& gl, GLuint program);

}  // namespace avt
