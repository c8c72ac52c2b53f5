#include "app/studio/study/qmap_images.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

namespace avt {

namespace {

// OpenCV's colour maps, sampled once into RGB look-up tables.
cv::Mat colormap_lut(int map) {
  cv::Mat ramp(256, 1, CV_8UC1);
  for (int i = 0; i < 256; ++i) ramp.at<uchar>(i) = static_cast<uchar>(i);
  cv::Mat bgr, rgb;
  cv::applyColorMap(ramp, bgr, map);
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace

cv::Vec3b viridis_rgb(double t) {
  static const cv::Mat lut = colormap_lut(cv::COLORMAP_VIRIDIS);
  return lut.at<cv::Vec3b>(static_cast<int>(std::clamp(t, 0.0, 1.0) * 255 + 0.5));
}

cv::Vec3b action_rgb(int action) {
  // Eleven hues spread over the rainbow map, so neighbouring actions differ.
  static const cv::Mat lut = colormap_lut(cv::COLORMAP_RAINBOW);
  return lut.at<cv::Vec3b>(std::clamp(action, 0, kActionCount - 1) * 255 / (kActionCount - 1));
}

std::vector<cv::Mat> qmap_images(const SpatialQmap& map, int cell_px) {
  std::vector<cv::Mat> images;
  const double span = std::max(map.q_max - map.q_min, 1e-9);
  for (int image = 0; image < kQmapImages; ++image) {
    cv::Mat cells(map.rows, map.columns, CV_8UC3);
    for (int r = 0; r < map.rows; ++r)
      for (int c = 0; c < map.columns; ++c) {
        const SpatialQmapCell& cell = map.at(c, r);
        cells.at<cv::Vec3b>(r, c) =
            image < kActionCount ? viridis_rgb((cell.q[image] - map.q_min) / span) : action_rgb(cell.greedy);
      }
    cv::Mat scaled;
    cv::resize(cells, scaled, cv::Size(map.columns * cell_px, map.rows * cell_px), 0, 0, cv::INTER_NEAREST);
    images.push_back(scaled);
  }
  return images;
}

}  // namespace avt
