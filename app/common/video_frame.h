#pragma once
// One video frame: the chaser camera (left) and the observer view (right), with an overlay.
#include <string>

#include "engine/image/image.h"

namespace avt {

struct FrameOverlay {
  int step = 0;           // steps
  double reward = 0;      // this step's reward
  double error_m = 0;     // m, tracking error e
  bool in_view = false;
  std::string agent;      // agent name
};

// Both inputs RGB; the result is BGR for the video writer, its buffer reused across calls.
void compose_video_frame(const Image8u3& camera_rgb, const Image8u3& observer_rgb, const FrameOverlay& overlay,
                         Image8u3& out_bgr);

}  // namespace avt
