#pragma once
// An offscreen OpenGL 3.3 core context on OSMesa (llvmpipe): no display needed.
#include <memory>
#include <vector>

namespace avt {

class GlContext {
 public:
  GlContext();  // throws std::runtime_error when OSMesa cannot create a core context
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds this context to the calling thread; cheap when it is already current.
  void make_current();

 private:
  struct Handle;
  std::unique_ptr<Handle> handle_;
  std::vector<unsigned char> backing_;  // OSMesa's own (unused) framebuffer; we draw to FBOs
};

}  // namespace avt
