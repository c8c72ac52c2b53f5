#pragma once
// The PBVS tracker's first box, taken from the first frame's depth (DESIGN.md §Agents, pbvs 1).
#include <opencv2/core.hpp>
#include <optional>

namespace avt {

// Smallest side a first box may have; SNCOAT also refused to start a tracker on less.
inline constexpr int kMinInitialBoxSide_px = 5;  // px

// Bounding box of the largest connected blob of pixels with depth in (0, far_m), or nullopt
// when there is none of at least kMinInitialBoxSide_px on each side.
// depth_m: CV_32FC1, metres along the optical axis, 0 where nothing is in range.
std::optional<cv::Rect> initial_box(const cv::Mat& depth_m, double far_m);

}  // namespace avt
