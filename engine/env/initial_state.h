#pragma once
// Initial target states in C (paper §II-C and DESIGN.md §Initial state), motion presets included.
#include <Eigen/Geometry>
#include <random>

#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct TargetStart {
  Eigen::Vector3d p_C_T_m;        // m, position of the centre of mass in C
  Eigen::Vector3d v_C_T_mps;      // m/s, linear velocity in C axes
  Eigen::Quaterniond q_C_T;       // attitude of T in C
  Eigen::Vector3d w_T_radps;      // rad/s, angular velocity in T
};

// Redraws the position until the centre is in view (at most 1000 draws, then keeps the last).
// The orbital presets place the target relative to the chaser's centre (the LVLH origin),
// which sits p_B_C_m behind the camera at reset.
TargetStart draw_target_start(const TargetSpec& target, const EpisodeSpec& episode, const OrbitSpec& orbit,
                              const Eigen::Vector3d& p_B_C_m, const Intrinsics& camera, std::mt19937_64& rng);

// A uniformly random rotation (Shoemake), from the episode's generator.
Eigen::Quaterniond random_rotation(std::mt19937_64& rng);

// True for the presets of natural orbital motion (ellipse ... random_orbit).
bool is_orbital_preset(MotionPreset preset);

// Unit direction in C of a Fig. 16 motion preset (zero for the others).
Eigen::Vector3d motion_direction_C(MotionPreset preset);

}  // namespace avt
