#pragma once
// What agents see (camera only) and what they must not (ground truth, in StepInfo).
#include <Eigen/Geometry>
#include <vector>

#include "engine/image/image.h"
#include "engine/physics/body_state.h"

namespace avt {

// Views into the episode state's buffers: valid until the next step, reset or restore.
struct Observation {
  Image8u3 rgb;         // H x W, RGB order (blurred when blur is on)
  Image32f1 depth_m;    // H x W, metres along the optical axis, 0 = nothing in range
  int step = 0;         // steps since reset
  double time_s = 0;    // s of simulated time since reset
};

// Ground truth for logging, rewards and oracles; never part of the observation.
struct StepInfo {
  Eigen::Vector3d p_C_T_m = Eigen::Vector3d::Zero();          // m, tracked target in C
  Eigen::Quaterniond q_C_T = Eigen::Quaterniond::Identity();  // attitude of T in C
  bool in_view = false;           // centre inside the view pyramid, within the clips
  double error_m = 0;             // m, e = |p_C_T - r*|
  double pointing_error_deg = 0;  // deg, angle between the optical axis z_C and the line of sight to p_C_T
  bool collision = false;         // chaser touched a target during the step
  double delta_v_mps = 0;         // m/s, chaser delta-v spent since reset (|F|/m dt, or the servo's velocity changes)
  int lost_steps = 0;             // steps, consecutive lost count of the delayed ending
  double noise_factor = 1;        // unitless actuator factor drawn this step
  double delay_s = 0;             // s, extra period drawn this step
  Eigen::Vector3d push_I_N = Eigen::Vector3d::Zero();  // N in I, user's push on the tracked target during the step (studio)
  Image8u1 mask;                  // 1 on the tracked target, other ids elsewhere
  PixelRect bbox;                 // px, bounding box of the tracked target's mask (empty if unseen)
  BodyState chaser;               // chaser state in I
  std::vector<BodyState> targets; // target states in I (body frame T)
};

struct StepResult {
  Observation observation;
  double reward = 0;
  bool terminated = false;  // lost for more than W steps
  bool truncated = false;   // reached max_steps
  StepInfo info;
};

}  // namespace avt
