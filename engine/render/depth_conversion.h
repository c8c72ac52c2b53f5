#pragma once
// Window depth d in [0, 1] of the engine's projection (projection_from_intrinsics) to metric
// depth along the camera's z, in m: z = 2fn / ((f + n) - (2d - 1)(f - n)); the sky (d = 1)
// reads 0. Built with -fno-trapping-math (engine/CMakeLists.txt) so that the loop vectorises;
// each value's bits are those of the scalar formula (tests/engine/render/depth_conversion_test.cpp).
namespace avt {

void window_to_metric_depth(const float* window_depth, float* depth_m, int count, float near_m, float far_m);

}  // namespace avt
