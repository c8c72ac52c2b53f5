#pragma once
// Compiling and linking one GLSL program from its vertex and fragment sources (engine-internal).
#include "engine/render/gl.h"

namespace avt {

// Needs a current GL context; throws std::runtime_error with the compiler's log on failure.
GLuint link_program(const char* vertex_source, const char* fragment_source);

}  // namespace avt
