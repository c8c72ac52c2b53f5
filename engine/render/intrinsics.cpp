#include "engine/render/intrinsics.h"

#include <cmath>
#include <numbers>

namespace avt {

Intrinsics Intrinsics::from_camera(const CameraSpec& camera) {
  // Eq. 4, with the angle converted to radians (SNCOAT passed degrees to tan).
  const double ax = camera.fov_x_deg * std::numbers::pi / 180.0;
  const double ay = camera.fov_y_deg * std::numbers::pi / 180.0;
  Intrinsics k;
  k.width_px = camera.width_px;
  k.height_px = camera.height_px;
  k.fx = camera.width_px / (2.0 * std::tan(ax / 2.0));
  k.fy = camera.height_px / (2.0 * std::tan(ay / 2.0));
  k.cx = camera.width_px / 2.0;
  k.cy = camera.height_px / 2.0;
  k.near_m = camera.near_m;
  k.far_m = camera.far_m;
  return k;
}

Intrinsics Intrinsics::scaled(int factor) const {
  Intrinsics k = *this;
  k.fx *= factor;
  k.fy *= factor;
  k.cx *= factor;
  k.cy *= factor;
  k.width_px *= factor;
  k.height_px *= factor;
  return k;
}

Eigen::Matrix3d Intrinsics::matrix() const {
  Eigen::Matrix3d m;
  m << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return m;
}

Eigen::Vector2d Intrinsics::project(const Eigen::Vector3d& p_C) const {
  return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
}

Eigen::Vector3d Intrinsics::back_project(double u, double v, double z_m) const {
  return {(u - cx) * z_m / fx, (v - cy) * z_m / fy, z_m};
}

bool Intrinsics::in_view(const Eigen::Vector3d& p_C) const {
  if (p_C.z() < near_m || p_C.z() > far_m) return false;
  const Eigen::Vector2d uv = project(p_C);
  return uv.x() >= 0 && uv.x() <= width_px && uv.y() >= 0 && uv.y() <= height_px;
}

}  // namespace avt
