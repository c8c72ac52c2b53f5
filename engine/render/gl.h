#pragma once
// One place that pulls in OpenGL. The engine calls GL through a table of entry points that
// libEGL (or libOSMesa, per $AVT_GL: engine/render/gl_backend.h) is opened for (dlopen) when the
// first GlContext is made, instead of linking it: either brings LLVM (llvmpipe), libglapi and
// more (libOSMesa: libGLX and X11), and loading them cost every
// `avt` command about 60 ms on a quiet machine and over 0.2 s on a loaded one, rendering or
// not (`avt --help`, `avt scene validate`, `avt experiment status`). Commands that render pay
// it once, when their first environment compiles its world.
//
// Rule: engine code calls gl().Name(...) (never a bare gl* function: nothing may bind to
// libEGL or libOSMesa at link time; the ctest Engine.GlIsOpenedNotLinked checks the engine
// library for undefined gl*, egl* and OSMesa* symbols). The prototypes below are only used
// through decltype.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>

namespace avt {

// X(Name): the entry point "gl" #Name, every one the engine's renderer uses.
#define AVT_ENGINE_GL_FUNCTIONS(X)                                                                                   \
  X(ActiveTexture) X(AttachShader) X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer) X(BindTexture)              \
  X(BindVertexArray) X(BufferData) X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(CompileShader)                \
  X(CreateProgram) X(CreateShader) X(DeleteBuffers) X(DeleteFramebuffers) X(DeleteProgram) X(DeleteRenderbuffers)   \
  X(DeleteShader) X(DeleteTextures) X(DeleteVertexArrays) X(DrawElements) X(Enable) X(EnableVertexAttribArray)      \
  X(FramebufferRenderbuffer) X(FrontFace) X(GenBuffers) X(GenFramebuffers) X(GenRenderbuffers) X(GenTextures)       \
  X(GenVertexArrays) X(GenerateMipmap) X(GetProgramiv) X(GetShaderInfoLog) X(GetShaderiv) X(GetString)       \
  X(GetUniformLocation) X(LinkProgram) X(PixelStorei) X(ReadPixels) X(RenderbufferStorage) X(ShaderSource)          \
  X(TexImage2D) X(TexParameteri) X(Uniform1f) X(Uniform1i) X(Uniform3fv) X(UniformMatrix3fv) X(UniformMatrix4fv)    \
  X(UseProgram) X(VertexAttribPointer) X(Viewport)                                                                \
  X(BlendFuncSeparate) X(DepthMask) X(Disable) X(DrawArrays) X(Uniform2f) X(Uniform4f)                          \
  X(BlitFramebuffer) X(GetIntegerv) X(PolygonOffset) X(FramebufferTexture2D) X(DrawBuffer) X(ReadBuffer)

struct GlFunctions {
#define AVT_GL_MEMBER(Name) decltype(&::gl##Name) Name = nullptr;
  AVT_ENGINE_GL_FUNCTIONS(AVT_GL_MEMBER)
#undef AVT_GL_MEMBER
};

namespace detail {
extern GlFunctions gl_functions;  // filled by load_gl_functions(), then never written again
}

// Opens the backend $AVT_GL names (EGL, falling back to OSMesa with a notice) and resolves
// every entry point, once per process (thread-safe). Throws InputError for a bad $AVT_GL and
// std::runtime_error naming the library or the entry point that is missing.
void load_gl_functions();

// The table. Valid once a GlContext exists (its constructor loads it); before that every
// entry is null.
inline const GlFunctions& gl() { return detail::gl_functions; }

}  // namespace avt
