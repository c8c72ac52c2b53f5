#pragma once
// The chaser's reaction-wheel attitude loop ($.chaser.attitude = controlled, docs/orbit.md
// "Pointing"): a PD on the quaternion error, written as a cascade so its two bounds hold by
// construction. The attitude error phi (rotation vector in B) asks for a body rate
//   w_cmd = (w_n / (2 zeta)) phi,  clipped to |w_cmd| <= w_max,
// and the wheels' torque tracks it,
//   tau = 2 zeta w_n J (w_cmd - w),  scaled down as a whole until |tau_i| <= tau_max,
// which unsaturated is tau = J (w_n^2 phi - 2 zeta w_n w). The body obeys J dw/dt = tau (the
// wheels' controller cancels the gyroscopic term w x J w), so over a substep h the rate moves
// a fraction <= 1 of the way to w_cmd (the loop gain is capped at 1/h) and |w| never exceeds
// w_max.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/scene/scene_spec.h"

namespace avt {

struct AttitudeLimits {
  double max_torque_nm = 1.0;       // N m, per-axis bound of the wheels' torque on B
  double max_rate_radps = 0.1;      // rad/s, bound of the commanded |w|
  double bandwidth_radps = 0.8;     // rad/s, natural frequency w_n of the unsaturated loop
  double damping = 1.0;             // unitless, damping ratio zeta
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Ones();  // kg m^2, principal inertia about x, y, z of B

  // The scene's bounds; inertia_kgm2 [0, 0, 0] becomes the solid box's m (b^2 + c^2) / 12.
  static AttitudeLimits from_chaser(const ChaserSpec& chaser);
};

// The rotation vector (rad, in B) that turns B onto the target attitude: the shortest way.
Eigen::Vector3d attitude_error_B(const Eigen::Quaterniond& q_I_B, const Eigen::Quaterniond& q_I_B_target);

// The wheels' torque on B (N m, in B) for one substep of h_s at body rate w_B_radps (in B).
Eigen::Vector3d attitude_torque_B(const AttitudeLimits& limits, const Eigen::Quaterniond& q_I_B,
                                  const Eigen::Vector3d& w_B_radps, const Eigen::Quaterniond& q_I_B_target,
                                  double h_s);

}  // namespace avt
