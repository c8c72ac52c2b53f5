#pragma once
// A world image (chaser camera, depth map, observer view, thumbnail) shown by ImGui: a GL
// texture in the UI's context, re-uploaded from a CPU image when a new frame arrives.
#include <imgui.h>

#include <opencv2/core.hpp>

#include "app/studio/gl/ui_gl_name.h"

namespace avt {

class UiTexture {
 public:
  explicit UiTexture(const UiGl& gl);
  // rgb: CV_8UC3 in RGB order (any size; the texture follows it). Empty images are ignored.
  void upload(const cv::Mat& rgb);
  ImTextureID id() const;
  cv::Size size() const { return size_; }
  bool empty() const { return size_.area() == 0; }

 private:
  const UiGl* gl_;
  UiGlName texture_;
  cv::Size size_;     // px of the last upload
};

}  // namespace avt
