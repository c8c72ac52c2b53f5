#include "app/studio/model/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace avt {

namespace {
constexpr double kDegPerPx = 0.3;        // deg of turn per px of drag
constexpr double kMaxPitchDeg = 89.0;    // deg; keeps the view off the singular up axis
constexpr double kMinDistanceM = 0.5;    // m
constexpr double kMaxDistanceM = 500.0;  // m
constexpr double kZoomPerStep = 0.9;     // distance factor per wheel step
constexpr double kDegToRad = M_PI / 180.0;
}  // namespace

void OrbitCamera::orbit(double dx_px, double dy_px) {
  yaw_deg = std::remainder(yaw_deg + dx_px * kDegPerPx, 360.0);
  pitch_deg = std::clamp(pitch_deg + dy_px * kDegPerPx, -kMaxPitchDeg, kMaxPitchDeg);
}

void OrbitCamera::pan(double dx_px, double dy_px, double metres_per_px) {
  // Dragging right moves the scene right, i.e. the focus left along O's x axis.
  const Eigen::Matrix3d R_I_O = pose(Eigen::Vector3d::Zero()).linear();
  pan_I_m -= (R_I_O.col(0) * dx_px + R_I_O.col(1) * dy_px) * metres_per_px;
}

void OrbitCamera::zoom(double wheel_steps) {
  distance_m = std::clamp(distance_m * std::pow(kZoomPerStep, wheel_steps), kMinDistanceM, kMaxDistanceM);
}

Eigen::Vector3d OrbitCamera::focus_I(const Eigen::Vector3d& follow_point_I) const {
  return (follow ? follow_point_I : Eigen::Vector3d::Zero()) + pan_I_m;
}

Eigen::Isometry3d OrbitCamera::pose(const Eigen::Vector3d& follow_point_I) const {
  const double yaw = yaw_deg * kDegToRad, pitch = pitch_deg * kDegToRad;
  // Unit vector from the focus to the eye; I's up is -y.
  const Eigen::Vector3d to_eye(std::cos(pitch) * std::sin(yaw), -std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
  // O looks at the focus (z), keeps I's down as its down (y), and x completes the frame.
  const Eigen::Vector3d z_O = -to_eye;
  const Eigen::Vector3d x_O = Eigen::Vector3d::UnitY().cross(z_O).normalized();
  const Eigen::Vector3d y_O = z_O.cross(x_O);
  Eigen::Isometry3d T_I_O = Eigen::Isometry3d::Identity();
  T_I_O.linear().col(0) = x_O;
  T_I_O.linear().col(1) = y_O;
  T_I_O.linear().col(2) = z_O;
  T_I_O.translation() = focus_I(follow_point_I) + to_eye * distance_m;
  return T_I_O;
}

bool operator==(const OrbitCamera& a, const OrbitCamera& b) {
  return a.yaw_deg == b.yaw_deg && a.pitch_deg == b.pitch_deg && a.distance_m == b.distance_m &&
         a.follow == b.follow && a.pan_I_m == b.pan_I_m;
}

}  // namespace avt
