#include "engine/env/initial_state.h"

#include <cmath>
#include <numbers>

namespace avt {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kMaxInViewTries = 1000;

Eigen::Quaterniond from_roll_pitch_yaw_deg(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(rpy.z() * kDegToRad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y() * kDegToRad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x() * kDegToRad, Eigen::Vector3d::UnitX());
}
}  // namespace

Eigen::Quaterniond random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = 2 * std::numbers::pi * u(rng), u3 = 2 * std::numbers::pi * u(rng);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return Eigen::Quaterniond(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

Eigen::Vector3d motion_direction_C(MotionPreset preset) {
  switch (preset) {
    case MotionPreset::Left: return {-1, 0, 0};
    case MotionPreset::Right: return {1, 0, 0};
    case MotionPreset::Up: return {0, -1, 0};
    case MotionPreset::Down: return {0, 1, 0};
    case MotionPreset::Forward: return {0, 0, 1};
    case MotionPreset::Backward: return {0, 0, -1};
    default: return Eigen::Vector3d::Zero();
  }
}

TargetStart draw_target_start(const TargetSpec& target, const EpisodeSpec& episode,
                              const Intrinsics& camera, std::mt19937_64& rng) {
  const InitialStateSpec& s = target.initial;
  TargetStart start;
  if (s.random) {
    std::normal_distribution<double> xy(0.0, s.position_std_xy_m);
    std::uniform_real_distribution<double> z(s.depth_min_m, s.depth_max_m);
    std::normal_distribution<double> velocity(0.0, s.velocity_std_mps);
    std::uniform_real_distribution<double> spin(-s.max_spin_degps, s.max_spin_degps);
    // Redraw until the target starts in view (paper: every episode starts tracked).
    for (int tries = 0; tries < kMaxInViewTries; ++tries) {
      start.p_C_T_m = {xy(rng), xy(rng), z(rng)};
      if (camera.in_view(start.p_C_T_m)) break;
    }
    start.v_C_T_mps = {velocity(rng), velocity(rng), velocity(rng)};
    start.q_C_T = random_rotation(rng);
    start.w_T_radps = Eigen::Vector3d(spin(rng), spin(rng), spin(rng)) * kDegToRad;
  } else {
    start.p_C_T_m = s.p_C_T_m;
    start.v_C_T_mps = s.v_C_T_mps;
    start.q_C_T = from_roll_pitch_yaw_deg(s.attitude_deg);
    start.w_T_radps = s.w_T_degps * kDegToRad;
  }
  // Motion presets override the drawn motion: Fig. 16 patterns start at r* and translate only.
  const Eigen::Vector3d direction = motion_direction_C(target.motion);
  if (!direction.isZero()) {
    start.p_C_T_m = episode.r_star_m;
    start.v_C_T_mps = direction * target.motion_speed_mps;
    start.w_T_radps.setZero();
  } else if (target.motion == MotionPreset::Drift) {
    start.w_T_radps.setZero();
  }
  return start;
}

}  // namespace avt
