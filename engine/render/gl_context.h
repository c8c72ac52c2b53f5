#pragma once
// An offscreen OpenGL 3.3 core context with no display: EGL (surfaceless or device platform)
// or OSMesa, as $AVT_GL chooses (engine/render/gl_backend.h). The renderer draws into
// framebuffer objects, so the context has no surface of its own.
#include <memory>
#include <string>

namespace avt {

class NativeContext;  // engine/render/native_context.h, engine-internal

class GlContext {
 public:
  // Loads the backend on the first call of the process. Throws InputError for a bad $AVT_GL,
  // std::runtime_error when no backend can create a core context.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds this context to the calling thread; cheap when it is already current.
  void make_current();
  // GL_RENDERER of this context: "llvmpipe (LLVM ...)" on the CPU, the GPU's name on a node.
  std::string renderer();

 private:
  std::unique_ptr<NativeContext> native_;
};

}  // namespace avt
