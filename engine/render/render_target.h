#pragma once
// An offscreen framebuffer (RGBA8 colour whose alpha carries the object id, float depth)
// with read-back buffers allocated once and reused every frame.
#include <opencv2/core.hpp>

#include "engine/render/gl_object.h"
#include "engine/render/intrinsics.h"

namespace avt {

struct CameraImages {
  cv::Mat rgb;      // CV_8UC3, H x W, RGB order
  cv::Mat depth_m;  // CV_32FC1, metres along the optical axis, 0 where nothing is in range
  cv::Mat mask;     // CV_8UC1, object id per pixel (0 = background)
};

class RenderTarget {
 public:
  RenderTarget(int width_px, int height_px);  // needs a current GL context
  void bind() const;
  // Reads colour, id and depth, converting window depth to metric depth for these clips.
  void read_back(const Intrinsics& intrinsics, CameraImages& out);
  int width_px() const { return width_; }
  int height_px() const { return height_; }

 private:
  int width_;
  int height_;
  GlFramebuffer framebuffer_;
  GlRenderbuffer color_;
  GlRenderbuffer depth_;
  cv::Mat rgba_;         // CV_8UC4 staging buffer for glReadPixels
  cv::Mat window_depth_; // CV_32FC1 staging buffer, window depth in [0, 1]
};

}  // namespace avt
