#pragma once
// 3-D target position from a 2-D box and depth: the frustum average of paper Eq. 10-11.
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>

#include "engine/render/intrinsics.h"

namespace avt {

// Back-projects every pixel inside `box` (clipped to the image) whose depth lies in
// (0, k.far_m) through the intrinsics and returns the mean point, an estimate of p_C_T in m.
// Pixel (col, row) is seen at its centre (col + 0.5, row + 0.5), as in intrinsics.h.
// nullopt when the box holds no valid depth pixel. Allocation-free.
std::optional<Eigen::Vector3d> frustum_average(const cv::Mat& depth_m, const cv::Rect& box, const Intrinsics& k);

}  // namespace avt
