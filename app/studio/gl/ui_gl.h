#pragma once
// The OpenGL entry points the studio's UI drawing uses, as a table of function pointers
// resolved from whichever context draws the UI: the GLFW window (GLX) or OSMesa (offscreen).
//
// Why a table and not the global gl* symbols: libOSMesa exports every gl* symbol itself, and
// the studio links it for its offscreen UI context, so a plain glClear() anywhere in the studio
// would bind at link time to OSMesa's entry points. Those are right for an OSMesa context and
// wrong in principle for a window's GLX context (they only happen to reach it because Mesa's
// libGLX and libOSMesa share libglapi's per-thread dispatch; another driver behind GLVND would
// not). So UI code gets every GL function from the context provider:
// glfwGetProcAddress (-> glXGetProcAddressARB of libGL.so.1) in a window, OSMesaGetProcAddress
// offscreen, and the same drawing code then drives either context. (The engine's renderer has
// its own table, engine/render/gl.h.)
//
// Rules for app/studio: never include engine/render/gl.h, never call a gl* function directly
// (tests/app/studio checks the studio library for undefined gl* symbols).
#include <GL/gl.h>  // types and enums; its GL 1.1 prototypes are only used through decltype
#include <GL/glext.h>

#include <functional>

namespace avt {

// X(type, Name): one entry point, resolved as "gl" #Name.
#define AVT_UI_GL_FUNCTIONS(X)                                 \
  X(decltype(&::glBindTexture), BindTexture)                   \
  X(decltype(&::glClear), Clear)                               \
  X(decltype(&::glClearColor), ClearColor)                     \
  X(decltype(&::glDeleteTextures), DeleteTextures)             \
  X(decltype(&::glDisable), Disable)                           \
  X(decltype(&::glEnable), Enable)                             \
  X(decltype(&::glFinish), Finish)                             \
  X(decltype(&::glGenTextures), GenTextures)                   \
  X(decltype(&::glGetString), GetString)                       \
  X(decltype(&::glPixelStorei), PixelStorei)                   \
  X(decltype(&::glReadPixels), ReadPixels)                     \
  X(decltype(&::glScissor), Scissor)                           \
  X(decltype(&::glTexImage2D), TexImage2D)                     \
  X(decltype(&::glTexParameteri), TexParameteri)               \
  X(decltype(&::glTexSubImage2D), TexSubImage2D)               \
  X(decltype(&::glViewport), Viewport)                         \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                     \
  X(PFNGLATTACHSHADERPROC, AttachShader)                       \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                           \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                 \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation)                     \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)             \
  X(PFNGLBUFFERDATAPROC, BufferData)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                     \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                     \
  X(PFNGLCREATESHADERPROC, CreateShader)                       \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                     \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                     \
  X(PFNGLDELETESHADERPROC, DeleteShader)                       \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)           \
  X(PFNGLDRAWELEMENTSBASEVERTEXPROC, DrawElementsBaseVertex)   \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                           \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                 \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                       \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)               \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                         \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                         \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                       \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                             \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)               \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                           \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)

struct UiGl {
#define AVT_UI_GL_MEMBER(type, name) type name = nullptr;
  AVT_UI_GL_FUNCTIONS(AVT_UI_GL_MEMBER)
#undef AVT_UI_GL_MEMBER
};

// A context provider's lookup: glfwGetProcAddress or OSMesaGetProcAddress.
using GlProc = void (*)();
using GlProcResolver = std::function<GlProc(const char* name)>;

// Resolves every entry for the context current on this thread; throws std::runtime_error
// naming the first entry point the context does not offer.
UiGl load_ui_gl(const GlProcResolver& resolve);

}  // namespace avt
