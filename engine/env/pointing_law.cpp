#include "engine/env/pointing_law.h"

#include <cmath>
#include <numbers>

namespace avt {

Eigen::Vector3d turn_towards_C(const Eigen::Vector3d& line_of_sight_C) {
  if (!(line_of_sight_C.z() > 0)) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d d = line_of_sight_C.normalized();
  const Eigen::Vector3d axis = Eigen::Vector3d::UnitZ().cross(d);  // |axis| = sin(angle)
  const double sin_angle = axis.norm();
  if (sin_angle < 1e-15) return Eigen::Vector3d::Zero();
  return std::atan2(sin_angle, d.z()) / sin_angle * axis;
}

Eigen::Vector3d turn_towards_pixel_C(const Intrinsics& intrinsics, double u_px, double v_px) {
  return turn_towards_C(intrinsics.back_project(u_px, v_px, 1.0));
}

double pointing_error_deg(const Eigen::Vector3d& p_C_m) {
  const double lateral_m = p_C_m.head<2>().norm();
  if (lateral_m == 0 && p_C_m.z() == 0) return 0;
  return std::atan2(lateral_m, p_C_m.z()) * 180.0 / std::numbers::pi;
}

}  // namespace avt
