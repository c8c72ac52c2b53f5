#pragma once
// Reward (paper Eq. 13-15) and the delayed ending (paper §II-C), as pure rules over numbers
// compiled once from the scene's EpisodeSpec (CompiledWorld holds one of each).
#include <Eigen/Core>

#include "engine/scene/scene_spec.h"

namespace avt {

// r = r_vis - lambda * e, with r_vis = +1 in view and -5 out of view (defaults), and the
// fuel term - fuel_weight * |delta-v of the step| when fuel_weight is not 0.
struct RewardRule {
  Eigen::Vector3d r_star_m{0.0, 0.0, 5.0};  // m, desired target position in C
  double lambda = 1.0;                      // 1/m, weight of the distance error
  double in_view_reward = 1.0;              // per step while in view
  double out_of_view_reward = -5.0;         // per step while out of view
  double fuel_weight = 0.0;                 // s/m, weight of the step's delta-v

  static RewardRule from(const EpisodeSpec& episode);
  double operator()(bool in_view, double error_m, double step_delta_v_mps = 0) const;
};

// The same rule straight from a spec, for code that holds no compiled world.
double step_reward(const EpisodeSpec& episode, bool in_view, double error_m, double step_delta_v_mps = 0);

// Counts consecutive lost steps (out of view, or e above lost_distance_m); the count itself
// lives in the episode state.
struct EndingRule {
  double lost_distance_m = 15.0;  // m, e above this counts as lost
  int patience_steps = 20;        // W: terminated when the lost count exceeds it
  int max_steps = 1000;           // steps, truncated at this many

  static EndingRule from(const EpisodeSpec& episode);
  // The lost count after a step with this outcome.
  int next_lost_steps(int lost_steps, bool in_view, double error_m) const;
  bool terminated(int lost_steps) const { return lost_steps > patience_steps; }
};

}  // namespace avt
