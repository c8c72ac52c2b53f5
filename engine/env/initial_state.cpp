#include "engine/env/initial_state.h"

#include <cmath>
#include <numbers>

#include "engine/orbit/hcw.h"
#include "engine/orbit/relative_dynamics.h"

namespace avt {

namespace {
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr int kMaxInViewTries = 1000;

Eigen::Quaterniond from_roll_pitch_yaw_deg(const Eigen::Vector3d& rpy) {
  return Eigen::AngleAxisd(rpy.z() * kDegToRad, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y() * kDegToRad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x() * kDegToRad, Eigen::Vector3d::UnitX());
}

// An orbital preset's relative state in L about the anchor (r* seen from the chaser's
// centre, in L), for mean motion n (docs/orbit.md).
RelativeState orbital_start_L(const TargetSpec& target, const Eigen::Vector3d& anchor_L, double n,
                              std::mt19937_64& rng) {
  const double a = target.motion_size_m;
  RelativeState s;
  switch (target.motion) {
    case MotionPreset::Ellipse:
      // Through anchor + a x_L with y' = -2 n x: closed, centred on the V-bar.
      return closed_ellipse_start(anchor_L + Eigen::Vector3d(a, 0, 0), n);
    case MotionPreset::AlongTrack:
      // y' = -1.5 n x keeps x constant: a lower (x < 0) or higher orbit drifting along-track.
      s.p_L_m = anchor_L + Eigen::Vector3d(a, 0, 0);
      s.v_L_mps = {0, -1.5 * n * s.p_L_m.x(), 0};
      return s;
    case MotionPreset::RadialHop:
      // A radial speed n a / 4 returns to x = 0 after half an orbit, a along-track closer.
      s.p_L_m = anchor_L;
      s.v_L_mps = {n * a / 4, -2 * n * anchor_L.x(), 0};
      return s;
    case MotionPreset::VBarStation:
      s.p_L_m = {0, anchor_L.norm(), 0};
      return s;
    case MotionPreset::RBarStation:
      s.p_L_m = {anchor_L.norm(), 0, 0};
      return s;
    default: {
      // RandomOrbit: a closed ellipse of drawn size and phase, a drawn cross-track swing.
      std::uniform_real_distribution<double> size(0.0, a), phase(0.0, 2 * std::numbers::pi);
      const double radial = size(rng), theta = phase(rng), cross = size(rng), psi = phase(rng);
      s.p_L_m = anchor_L + Eigen::Vector3d(radial * std::cos(theta), -2 * radial * std::sin(theta), cross * std::cos(psi));
      s.v_L_mps = {-radial * n * std::sin(theta), -2 * n * s.p_L_m.x(), -cross * n * std::sin(psi)};
      return s;
    }
  }
}
}  // namespace

bool is_orbital_preset(MotionPreset preset) {
  switch (preset) {
    case MotionPreset::Ellipse:
    case MotionPreset::AlongTrack:
    case MotionPreset::RadialHop:
    case MotionPreset::VBarStation:
    case MotionPreset::RBarStation:
    case MotionPreset::RandomOrbit: return true;
    default: return false;
  }
}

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

TargetStart draw_target_start(const TargetSpec& target, const EpisodeSpec& episode, const OrbitSpec& orbit,
                              const Eigen::Vector3d& p_B_C_m, const Intrinsics& camera, std::mt19937_64& rng) {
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
  } else if (is_orbital_preset(target.motion)) {
    // Orbital presets set the translation only (drawn after the rest, so the other draws
    // keep their values); C has I's axes at reset.
    const Eigen::Matrix3d R = R_L_I(orbit.boresight);
    const RelativeState orbital =
        orbital_start_L(target, R * (episode.r_star_m + p_B_C_m), reference_mean_motion(orbit), rng);
    start.p_C_T_m = R.transpose() * orbital.p_L_m - p_B_C_m;
    start.v_C_T_mps = R.transpose() * orbital.v_L_mps;
  }
  return start;
}

}  // namespace avt
