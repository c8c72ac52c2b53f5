#pragma once
// Reads the frame the UI just drew (window back buffer or OSMesa buffer) for screenshots
// and the window video: the same call in both modes.
#include <opencv2/core.hpp>

#include "app/studio/gl/ui_gl.h"

namespace avt {

// Fills `bgr` (CV_8UC3, top row first) with the framebuffer's `size` pixels.
void read_frame_bgr(const UiGl& gl, cv::Size size, cv::Mat& bgr);

}  // namespace avt
