#pragma once
// The observer view's camera, steered with the mouse: it orbits a focus point (yaw, pitch,
// distance), pans the focus in the image plane, and can follow the chaser and its target.
// Pose convention as every camera here: O has x right, y down, z forward (OpenCV).
#include <Eigen/Geometry>

namespace avt {

struct OrbitCamera {
  double yaw_deg = -38.0;    // deg, about I's up axis (-y); 0 looks along +z of I, like the chaser
  double pitch_deg = 26.0;   // deg, eye elevation above I's x-z plane (positive: from above)
  double distance_m = 12.0;  // m, eye to focus
  bool follow = true;        // focus = midpoint of chaser and tracked target (+ pan)
  Eigen::Vector3d pan_I_m = Eigen::Vector3d::Zero();  // m, focus offset in I (from origin if not following)

  // Mouse drag of (dx, dy) px turns the view (left drag).
  void orbit(double dx_px, double dy_px);
  // Mouse drag of (dx, dy) px moves the focus in the image plane (right drag), so the scene
  // follows the mouse; `metres_per_px` is the image scale at the focus distance.
  void pan(double dx_px, double dy_px, double metres_per_px);
  // Mouse wheel: each step moves the eye 10 % closer (positive) or farther (negative).
  void zoom(double wheel_steps);

  // T_I_O for a follow point in I (used only when `follow`).
  Eigen::Isometry3d pose(const Eigen::Vector3d& follow_point_I) const;
  Eigen::Vector3d focus_I(const Eigen::Vector3d& follow_point_I) const;
};

bool operator==(const OrbitCamera& a, const OrbitCamera& b);

}  // namespace avt
