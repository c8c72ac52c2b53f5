#pragma once
// The LVLH (Hill) frame L of an orbit: x radial (away from the Earth), y along-track (in the
// direction of flight for a circular orbit), z along the orbit normal (DESIGN.md's frames).
#include <Eigen/Core>

#include "engine/orbit/two_body.h"

namespace avt {

// Rotates L coordinates into E, for the frame of `reference`.
Eigen::Matrix3d R_E_L(const OrbitState& reference);
// rad/s in L, the frame's angular velocity h / r^2 along z.
Eigen::Vector3d w_L_radps(const OrbitState& reference);

// Relative position and velocity of `body` in the LVLH frame of `reference` (velocity as
// seen in the rotating frame), and back.
struct RelativeState {
  Eigen::Vector3d p_L_m = Eigen::Vector3d::Zero();    // m
  Eigen::Vector3d v_L_mps = Eigen::Vector3d::Zero();  // m/s, d/dt in L
};
RelativeState relative_state(const OrbitState& reference, const OrbitState& body);
OrbitState absolute_state(const OrbitState& reference, const RelativeState& relative);

}  // namespace avt
