#pragma once
// A spatial Q map as the Study panel's textures: one RGB image per action on one colour scale
// (OpenCV's viridis, low to high Q), then the greedy action in eleven distinct colours. Each
// grid cell is `cell_px` square; row 0 is the image's top row, as in the CLI's figures.
#include <opencv2/core.hpp>
#include <vector>

#include "app/study/qmap_study.h"

namespace avt {

inline constexpr int kQmapImages = kActionCount + 1;  // eleven Q maps and the greedy map

std::vector<cv::Mat> qmap_images(const SpatialQmap& map, int cell_px);
// RGB of `t` in [0, 1] on the viridis scale, and of a discrete action.
cv::Vec3b viridis_rgb(double t);
cv::Vec3b action_rgb(int action);

}  // namespace avt
