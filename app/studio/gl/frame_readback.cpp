#include "app/studio/gl/frame_readback.h"

#include <opencv2/imgproc.hpp>

namespace avt {

void read_frame_bgr(const UiGl& gl, cv::Size size, cv::Mat& bgr) {
  thread_local cv::Mat rgba;  // staging buffer reused across frames
  rgba.create(size, CV_8UC4);
  gl.Finish();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.ReadPixels(0, 0, size.width, size.height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data);
  // GL's row 0 is the bottom of the window.
  cv::flip(rgba, rgba, 0);
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
}

}  // namespace avt
