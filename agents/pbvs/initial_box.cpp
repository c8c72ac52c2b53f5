#include "agents/pbvs/initial_box.h"

#include <cassert>
#include <opencv2/imgproc.hpp>

namespace avt {

std::optional<cv::Rect> initial_box(const cv::Mat& depth_m, double far_m) {
  assert(depth_m.type() == CV_32FC1);
  // Something is seen where the depth is inside the clip range (0 means nothing).
  const cv::Mat seen = (depth_m > 0) & (depth_m < far_m);

  // Largest blob by pixel count (8-connected). Like SNCOAT's toolkit we keep one object, but we
  // rank by pixel count rather than by contour area, which is zero for a one-pixel-wide boom.
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(seen, labels, stats, centroids, 8, CV_32S);
  int best = -1;
  for (int label = 1; label < count; ++label)  // label 0 is the background
    if (best < 0 || stats.at<int>(label, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = label;
  if (best < 0) return std::nullopt;

  const cv::Rect box(stats.at<int>(best, cv::CC_STAT_LEFT), stats.at<int>(best, cv::CC_STAT_TOP),
                     stats.at<int>(best, cv::CC_STAT_WIDTH), stats.at<int>(best, cv::CC_STAT_HEIGHT));
  if (box.width < kMinInitialBoxSide_px || box.height < kMinInitialBoxSide_px) return std::nullopt;
  return box;
}

}  // namespace avt
