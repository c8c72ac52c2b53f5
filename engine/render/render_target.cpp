#include "engine/render/render_target.h"

#include <opencv2/imgproc.hpp>
#include "engine/image/cv_image.h"
#include <stdexcept>

#include "engine/render/depth_conversion.h"
#include "engine/render/gl_object.h"

namespace avt {

namespace {
GLuint generate_framebuffer() {
  GLuint name = 0;
  gl().GenFramebuffers(1, &name);
  return name;
}
GLuint generate_renderbuffer() {
  GLuint name = 0;
  gl().GenRenderbuffers(1, &name);
  return name;
}
}  // namespace

struct RenderTarget::Gl {
  GlFramebuffer framebuffer{generate_framebuffer()};
  GlRenderbuffer color{generate_renderbuffer()};
  GlRenderbuffer depth{generate_renderbuffer()};
};

RenderTarget::~RenderTarget() {
  if (gl_) context_->make_current();  // a moved-from target holds nothing
}
RenderTarget::RenderTarget(RenderTarget&&) noexcept = default;
RenderTarget& RenderTarget::operator=(RenderTarget&&) noexcept = default;

RenderTarget::RenderTarget(GlContext& context, int width_px, int height_px)
    : context_((context.make_current(), &context)),
      width_(width_px),
      height_(height_px),
      gl_(std::make_unique<Gl>()),
      rgba_(width_px, height_px),
      window_depth_(width_px, height_px) {
  gl().BindRenderbuffer(GL_RENDERBUFFER, gl_->color.get());
  gl().RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_, height_);
  gl().BindRenderbuffer(GL_RENDERBUFFER, gl_->depth.get());
  gl().RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, width_, height_);
  gl().BindFramebuffer(GL_FRAMEBUFFER, gl_->framebuffer.get());
  gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->color.get());
  gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, gl_->depth.get());
  if (gl().CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("offscreen framebuffer is incomplete");
}

void RenderTarget::bind() const {
  gl().BindFramebuffer(GL_FRAMEBUFFER, gl_->framebuffer.get());
  gl().Viewport(0, 0, width_, height_);
}

void RenderTarget::read_back(const Intrinsics& k, CameraImages& out) {
  read_pixels();
  convert(k, PixelRect{0, 0, width_, height_}, out);
}

void RenderTarget::read_pixels() {
  bind();
  gl().PixelStorei(GL_PACK_ALIGNMENT, 1);
  // The projection puts image row 0 at GL row 0, so no vertical flip is needed.
  gl().ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba_.data());
  gl().ReadPixels(0, 0, width_, height_, GL_DEPTH_COMPONENT, GL_FLOAT, window_depth_.data());
}

void RenderTarget::convert(const Intrinsics& k, const PixelRect& tile_px, CameraImages& out) const {
  const cv::Rect tile = to_cv(tile_px);
  const cv::Mat rgba = cv_view(rgba_)(tile), window_depth = cv_view(window_depth_)(tile);
  // Sized first, so that OpenCV writes into the images' own buffers.
  out.rgb.create(tile_px.width, tile_px.height);
  out.mask.create(tile_px.width, tile_px.height);
  out.depth_m.create(tile_px.width, tile_px.height);
  cv::Mat rgb = cv_view(out.rgb), mask = cv_view(out.mask);
  // cvtColor's dropping of alpha is SIMD; mixChannels is a scalar loop per channel pair.
  cv::cvtColor(rgba, rgb, cv::COLOR_RGBA2RGB);
  cv::extractChannel(rgba, mask, 3);
  const float n = static_cast<float>(k.near_m), f = static_cast<float>(k.far_m);
  for (int row = 0; row < tile_px.height; ++row)
    window_to_metric_depth(window_depth.ptr<float>(row), out.depth_m.row(row), tile_px.width, n, f);
}

}  // namespace avt
