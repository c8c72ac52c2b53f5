#pragma once
// The background's last image, kept while what it shows stays the same. With the chaser's
// attitude fixed, the Earth and the stars do not move in C from one step to the next, so every
// frame after the first copies one cached image (a blit) instead of ray-casting every pixel
// again; any change of the view, the sun or the intrinsics draws it anew. Engine-internal (GL).
#include <array>
#include <memory>

#include "engine/render/gl.h"

namespace avt {

// Everything a background's pixels depend on (intrinsics, the Earth view, the sun), as floats:
// equal keys give equal images. A fixed-size array, so the per-frame comparison allocates nothing.
using BackgroundKey = std::array<float, 35>;

class BackgroundCache {
 public:
  BackgroundCache();
  ~BackgroundCache();
  BackgroundCache(const BackgroundCache&) = delete;
  BackgroundCache& operator=(const BackgroundCache&) = delete;
  // True when the cached image was drawn for exactly `key` at width x height px.
  bool holds(const BackgroundKey& key, int width_px, int height_px) const;
  // Binds the cache's own framebuffer, cleared to 0 (as a frame's target is) with the viewport
  // at its origin, to draw the image for `key` into.
  void begin(const BackgroundKey& key, int width_px, int height_px);
  // Copies the cached image, pixel for pixel, into `framebuffer` at (x_px, y_px), then binds
  // that framebuffer again.
  void blit_into(GLuint framebuffer, int x_px, int y_px) const;

 private:
  struct Gl;  // the framebuffer and its RGBA8 colour buffer (the targets' format)
  std::unique_ptr<Gl> gl_;
  BackgroundKey key_{};  // what the cached image shows (valid once holding_)
  bool holding_ = false;  // an image has been drawn
  int width_px_ = 0, height_px_ = 0;
};

}  // namespace avt
