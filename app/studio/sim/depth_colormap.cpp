#include "app/studio/sim/depth_colormap.h"

#include <opencv2/imgproc.hpp>

namespace avt {

void colorize_depth(const cv::Mat& depth_m, double far_m, cv::Mat& rgb) {
  // 255 at the lens, 0 at the far clip; TURBO maps high values to red.
  cv::Mat scaled;
  depth_m.convertTo(scaled, CV_8UC1, -255.0 / far_m, 255.0);
  cv::Mat bgr;
  cv::applyColorMap(scaled, bgr, cv::COLORMAP_TURBO);
  bgr.setTo(cv::Scalar::all(0), depth_m <= 0);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
}

}  // namespace avt
