#pragma once
// One video frame: the chaser camera (left) and the observer view (right), with an overlay.
#include <opencv2/core.hpp>
#include <string>

namespace avt {

struct FrameOverlay {
  int step = 0;           // steps
  double reward = 0;      // this step's reward
  double error_m = 0;     // m, tracking error e
  bool in_view = false;
  std::string agent;      // agent name
};

// Both inputs RGB; the result is BGR for the video writer, reused across calls.
void compose_video_frame(const cv::Mat& camera_rgb, const cv::Mat& observer_rgb, const FrameOverlay& overlay,
                         cv::Mat& out_bgr);

}  // namespace avt
