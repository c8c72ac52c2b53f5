#include "engine/render/background_cache.h"

#include <stdexcept>

#include "engine/render/gl_object.h"

namespace avt {

struct BackgroundCache::Gl {
  GlFramebuffer framebuffer{gl_generate(gl().GenFramebuffers)};
  GlRenderbuffer color{gl_generate(gl().GenRenderbuffers)};
};

BackgroundCache::BackgroundCache() : gl_(std::make_unique<Gl>()) {}
BackgroundCache::~BackgroundCache() = default;

bool BackgroundCache::holds(const BackgroundKey& key, int width_px, int height_px) const {
  return holding_ && key == key_ && width_px == width_px_ && height_px == height_px_;
}

void BackgroundCache::begin(const BackgroundKey& key, int width_px, int height_px) {
  if (width_px != width_px_ || height_px != height_px_) {
    gl().BindRenderbuffer(GL_RENDERBUFFER, gl_->color.get());
    gl().RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
    gl().BindFramebuffer(GL_FRAMEBUFFER, gl_->framebuffer.get());
    gl().FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->color.get());
    if (gl().CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("background cache framebuffer is incomplete");
    width_px_ = width_px;
    height_px_ = height_px;
  }
  key_ = key;
  holding_ = true;
  gl().BindFramebuffer(GL_FRAMEBUFFER, gl_->framebuffer.get());
  gl().Viewport(0, 0, width_px, height_px);
  gl().ClearColor(0, 0, 0, 0);
  gl().Clear(GL_COLOR_BUFFER_BIT);
}

void BackgroundCache::blit_into(GLuint framebuffer, int x_px, int y_px) const {
  gl().BindFramebuffer(GL_READ_FRAMEBUFFER, gl_->framebuffer.get());
  gl().BindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
  gl().BlitFramebuffer(0, 0, width_px_, height_px_, x_px, y_px, x_px + width_px_, y_px + height_px_,
                       GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl().BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

}  // namespace avt
