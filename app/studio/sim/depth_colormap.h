#pragma once
// Depth images for people: metric depth in a colour map, near warm and far cool.
#include <opencv2/core.hpp>

namespace avt {

// depth_m: CV_32FC1 metres (0 = nothing in range); rgb: CV_8UC3 RGB, black where depth is 0.
void colorize_depth(const cv::Mat& depth_m, double far_m, cv::Mat& rgb);

}  // namespace avt
