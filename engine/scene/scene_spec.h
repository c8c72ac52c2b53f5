#pragma once
// SceneSpec: the editable, serialisable description of a scenario (tier 1 of DESIGN.md).
// Plain data with a default next to every field. Each field's key, unit, range and help stand
// in its struct's table in scene_fields.cpp, which reading, writing and validation walk.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/io/mesh_import_limits.h"

namespace avt {

enum class ActuatorMode { Force, Velocity, Position };

// What an agent's action is: one of the 11 discrete actions, or a point of [-1, 1]^3 that
// scales the actuator's bound per axis of B (SNCOAT's successor, the RAMAVT environment).
enum class ActionSpace { Discrete, Continuous };

// How a target moves from its initial state (paper Eq. 2 and Fig. 16).
enum class MotionPreset {
  None,      // initial velocities as given (or drawn), constant
  Left,      // starts at r*, moves along -x of C
  Right,     // +x of C
  Up,        // -y of C (OpenCV y points down)
  Down,      // +y of C
  Forward,   // +z of C (away from the chaser)
  Backward,  // -z of C (towards the chaser)
  Drift,     // uniform drift with the given velocity, no spin
  Tumble,    // torque-free tumbling with the mesh inertia and a random spin
};

struct ChaserSpec {
  double mass_kg = 113.9;                  // kg (paper §II-A)
  ActuatorMode actuator = ActuatorMode::Force;
  ActionSpace action_space = ActionSpace::Discrete;
  double max_force_n = 50.0;               // N, |u|inf bound in force mode
  double max_speed_mps = 5.0;              // m/s, |u'|inf bound in velocity mode
  double position_step_m = 0.5;            // m moved per action unit in position mode
  Eigen::Vector3d size_m{1.0, 1.0, 1.0};   // m, collision box edges (x, y, z of B)
};

struct CameraSpec {
  int width_px = 256;      // px
  int height_px = 256;     // px
  double fov_x_deg = 60;   // deg, horizontal field of view (alpha_x in Eq. 4)
  double fov_y_deg = 60;   // deg, vertical field of view (alpha_y in Eq. 4)
  double near_m = 0.1;     // m, near clip plane
  double far_m = 20.0;     // m, far clip plane; depth is 0 beyond it
  int supersample = 1;     // renders per axis (1: none), area-averaged down to W x H
};

// Initial state of a target: either fixed values or the paper's random distribution.
struct InitialStateSpec {
  bool random = true;                          // draw from the distribution below
  Eigen::Vector3d p_C_T_m{0.0, 0.0, 5.0};      // m, fixed position in C (random = false)
  Eigen::Vector3d v_C_T_mps{0.0, 0.0, 0.0};    // m/s, fixed linear velocity in C
  Eigen::Vector3d attitude_deg{0.0, 0.0, 0.0}; // deg, fixed roll-pitch-yaw of T in C
  Eigen::Vector3d w_T_degps{0.0, 0.0, 0.0};    // deg/s, fixed angular velocity in T
  double position_std_xy_m = 1.0;              // m, std of x and y in C (random)
  double depth_min_m = 2.0;                    // m, lower bound of z ~ U (random)
  double depth_max_m = 12.0;                   // m, upper bound of z ~ U (random)
  double velocity_std_mps = 0.3;               // m/s, std per axis (random)
  double max_spin_degps = 10.0;                // deg/s, |w| bound per axis (random)
};

struct TargetSpec {
  std::string model;             // library model name (assets/targets/manifest.json)
  std::string mesh_path;         // or a user mesh readable by assimp (relative to the scene)
  double scale = 1.0;            // unitless, applied to the mesh vertices
  double mass_kg = 500.0;        // kg, inertia follows from the mesh at uniform density
  bool tumble = false;           // true: torque-free rigid-body tumbling (gyroscopic terms)
  MotionPreset motion = MotionPreset::None;
  double motion_speed_mps = 0.3; // m/s, speed of the Fig. 16 motion patterns
  InitialStateSpec initial;
};

struct PerturbationSpec {
  bool actuator_noise = false;   // command *= f_a, f_a ~ N(1, noise_std) once per step
  double noise_std = 0.3;        // unitless
  bool time_delay = false;       // period becomes dt + D, D ~ U(0, max_delay_s)
  double max_delay_s = 0.5;      // s
  int blur_level = 0;            // 0 (off) .. 4; observation = mean of last level+1 frames
};

struct EpisodeSpec {
  double control_period_s = 0.1;               // s, one camera frame per control step
  int substeps = 10;                           // physics substeps per control period
  Eigen::Vector3d r_star_m{0.0, 0.0, 5.0};     // m, desired target position in C
  double lambda = 1.0;                         // 1/m, weight of the distance error
  double in_view_reward = 1.0;                 // reward per step while in view
  double out_of_view_reward = -5.0;            // reward per step while out of view
  double lost_distance_m = 15.0;               // m, e above this counts as lost
  int patience_steps = 20;                     // W: terminate when lost count exceeds it
  int max_steps = 1000;                        // truncate after this many steps
};

struct SceneSpec {
  std::string name = "unnamed";
  std::uint64_t seed = 0;             // default episode seed
  ChaserSpec chaser;
  CameraSpec camera;
  std::vector<TargetSpec> targets;    // the first one is the tracked target
  PerturbationSpec perturbations;
  EpisodeSpec episode;
  MeshImportLimits mesh_import;       // bounds of the child process that imports user meshes
  std::filesystem::path source_file;  // the scene file it was loaded from; names it in errors (not saved)
};

const char* to_string(ActuatorMode mode);
const char* to_string(MotionPreset preset);
const char* to_string(ActionSpace space);

}  // namespace avt
