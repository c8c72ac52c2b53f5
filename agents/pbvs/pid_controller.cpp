#include "agents/pbvs/pid_controller.h"

#include <cassert>

namespace avt {

void PidController::reset() {
  terms_ = PidTerms{};
  integral_ms_.setZero();
  previous_error_m_.setZero();
  rate_mps_.setZero();
  has_previous_ = false;
}

Eigen::Vector3d PidController::update(const Eigen::Vector3d& error_m, double dt_s) {
  assert(dt_s > 0);
  // Integral, clamped so the I term alone never exceeds integral_limit (anti-windup).
  integral_ms_ += error_m * dt_s;
  if (gains_.ki > 0) {
    const double bound_ms = gains_.integral_limit / gains_.ki;
    integral_ms_ = integral_ms_.cwiseMax(-bound_ms).cwiseMin(bound_ms);
  }

  // Error rate by finite difference, low-passed because it differentiates measurement noise.
  if (has_previous_) {
    const Eigen::Vector3d raw_mps = (error_m - previous_error_m_) / dt_s;
    const double keep = gains_.derivative_filter_s / (gains_.derivative_filter_s + dt_s);
    rate_mps_ = keep * rate_mps_ + (1 - keep) * raw_mps;
  }
  previous_error_m_ = error_m;
  has_previous_ = true;

  // The terms, then the actuator's saturation.
  terms_.p = gains_.kp * error_m;
  terms_.i = gains_.ki * integral_ms_;
  terms_.d = gains_.kd * rate_mps_;
  const double limit = gains_.output_limit;
  return (terms_.p + terms_.i + terms_.d).cwiseMax(-limit).cwiseMin(limit);
}

}  // namespace avt
