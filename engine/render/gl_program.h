#pragma once
// Engine-internal (GL): compiles and links one vertex + fragment shader pair.
#include "engine/render/gl.h"

namespace avt {

// Throws std::runtime_error with the compiler's log when a stage does not compile or link.
GLuint link_program(const char* vertex_source, const char* fragment_source);

}  // namespace avt
