#pragma once
// An offscreen framebuffer (RGBA8 colour whose alpha carries the object id, float depth)
// with read-back buffers allocated once and reused every frame.
#include <memory>

#include "engine/render/camera_images.h"
#include "engine/render/gl_context.h"
#include "engine/render/intrinsics.h"

namespace avt {

class RenderTarget {
 public:
  // Made in `context` (made current here), and freed in it: GL names are per context, so a
  // target freed while another context is current would delete that context's objects.
  RenderTarget(GlContext& context, int width_px, int height_px);
  ~RenderTarget();
  RenderTarget(RenderTarget&&) noexcept;
  RenderTarget& operator=(RenderTarget&&) noexcept;
  void bind() const;
  // Reads colour, id and depth, converting window depth to metric depth for these clips.
  void read_back(const Intrinsics& intrinsics, CameraImages& out);
  // The same in two halves, so that a batch of tiles converts in parallel: read_pixels copies
  // the framebuffer into the staging buffers (GL: the context's thread), and convert turns the
  // rect `tile_px` of them into camera images (no GL: any thread; tiles may not overlap `out`).
  void read_pixels();
  void convert(const Intrinsics& intrinsics, const PixelRect& tile_px, CameraImages& out) const;
  int width_px() const { return width_; }
  int height_px() const { return height_; }

 private:
  struct Gl;  // the framebuffer and its renderbuffers, in render_target.cpp (GL)
  GlContext* context_;  // not owned: the context its GL objects belong to
  int width_;
  int height_;
  std::unique_ptr<Gl> gl_;
  Image8u4 rgba_;           // staging buffer for glReadPixels: RGB and the object id
  Image32f1 window_depth_;  // staging buffer, window depth in [0, 1]
};

}  // namespace avt
