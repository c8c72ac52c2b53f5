#pragma once
// Per-axis PID (paper §III-B) with output saturation and a clamped integral (anti-windup).
#include <Eigen/Core>

namespace avt {

// Gains in command units: N in force mode, m/s in velocity mode, m in position mode.
struct PidGains {
  double kp = 0;                   // command unit per m of error
  double ki = 0;                   // command unit per (m s) of integrated error
  double kd = 0;                   // command unit per (m/s) of error rate
  double output_limit = 0;         // command units, |u|inf bound (the actuator's)
  double integral_limit = 0;       // command units, |I term| bound per axis (anti-windup)
  double derivative_filter_s = 0;  // s, time constant of the low-pass on the error rate (0 = none)
};

// The three terms of the last update, per axis, in command units.
struct PidTerms {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Vector3d i = Eigen::Vector3d::Zero();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
};

class PidController {
 public:
  PidController() = default;
  explicit PidController(const PidGains& gains) : gains_(gains) {}

  // Forgets the integral and the previous error.
  void reset();
  // One control step: error in m, dt in s (> 0). Returns p + i + d saturated to output_limit.
  // The first update after reset() has no previous error, so its D term is zero.
  Eigen::Vector3d update(const Eigen::Vector3d& error_m, double dt_s);

  const PidTerms& terms() const { return terms_; }
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  PidTerms terms_;
  Eigen::Vector3d integral_ms_ = Eigen::Vector3d::Zero();       // m s, integrated error
  Eigen::Vector3d previous_error_m_ = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d rate_mps_ = Eigen::Vector3d::Zero();          // m/s, filtered error rate
  bool has_previous_ = false;
};

}  // namespace avt
