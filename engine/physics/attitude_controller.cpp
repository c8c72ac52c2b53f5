#include "engine/physics/attitude_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace avt {

AttitudeLimits AttitudeLimits::from_chaser(const ChaserSpec& chaser) {
  AttitudeLimits limits;
  limits.max_torque_nm = chaser.max_wheel_torque_nm;
  limits.max_rate_radps = chaser.max_body_rate_degps * std::numbers::pi / 180.0;
  limits.bandwidth_radps = chaser.attitude_bandwidth_radps;
  limits.damping = chaser.attitude_damping;
  // A solid box: each moment is m/12 times the sum of the squares of the other two edges.
  const Eigen::Vector3d s2 = chaser.size_m.cwiseAbs2();
  const Eigen::Vector3d box_kgm2 = chaser.mass_kg / 12.0 * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
  limits.inertia_kgm2 = chaser.inertia_kgm2.isZero() ? box_kgm2 : chaser.inertia_kgm2;
  return limits;
}

Eigen::Vector3d attitude_error_B(const Eigen::Quaterniond& q_I_B, const Eigen::Quaterniond& q_I_B_target) {
  Eigen::Quaterniond q_B_target = (q_I_B.conjugate() * q_I_B_target).normalized();
  // q and -q are the same attitude: take the one with w >= 0, the rotation of at most pi.
  if (q_B_target.w() < 0) q_B_target.coeffs() *= -1;
  const double sin_half = q_B_target.vec().norm();
  if (sin_half < 1e-12) return 2.0 * q_B_target.vec();
  return 2.0 * std::atan2(sin_half, q_B_target.w()) / sin_half * q_B_target.vec();
}

Eigen::Vector3d attitude_torque_B(const AttitudeLimits& limits, const Eigen::Quaterniond& q_I_B,
                                  const Eigen::Vector3d& w_B_radps, const Eigen::Quaterniond& q_I_B_target,
                                  double h_s) {
  // Outer loop: the rate that closes the error, within the rate bound.
  const double zeta = limits.damping, w_n = limits.bandwidth_radps;
  Eigen::Vector3d w_cmd_B = w_n / (2.0 * zeta) * attitude_error_B(q_I_B, q_I_B_target);
  if (w_cmd_B.norm() > limits.max_rate_radps) w_cmd_B *= limits.max_rate_radps / w_cmd_B.norm();
  // Inner loop: a gain capped at 1/h never carries the rate past w_cmd within one substep.
  const double gain_per_s = std::min(2.0 * zeta * w_n, 1.0 / h_s);
  Eigen::Vector3d tau_B = gain_per_s * limits.inertia_kgm2.cwiseProduct(w_cmd_B - w_B_radps);
  // Saturation keeps the torque's direction, so the rate still moves straight towards w_cmd.
  const double largest_nm = tau_B.cwiseAbs().maxCoeff();
  if (largest_nm > limits.max_torque_nm) tau_B *= limits.max_torque_nm / largest_nm;
  return tau_B;
}

}  // namespace avt
