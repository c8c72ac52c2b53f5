#pragma once
// What one camera render reads back: colour, metric depth and object ids. No GL here, so
// any layer may hold images.
#include <opencv2/core.hpp>

namespace avt {

struct CameraImages {
  cv::Mat rgb;      // CV_8UC3, H x W, RGB order
  cv::Mat depth_m;  // CV_32FC1, metres along the optical axis, 0 where nothing is in range
  cv::Mat mask;     // CV_8UC1, object id per pixel (0 = background)
};

}  // namespace avt
