#pragma once
// Reward (paper Eq. 13-15) and the delayed ending (paper §II-C), as pure rules.
#include <Eigen/Core>

#include "engine/scene/scene_spec.h"

namespace avt {

// r = r_vis - lambda * e, with r_vis = +1 in view and -5 out of view (defaults).
double step_reward(const EpisodeSpec& episode, bool in_view, double error_m);

// Counts consecutive lost steps (out of view, or e above lost_distance_m).
class DelayedEnding {
 public:
  explicit DelayedEnding(const EpisodeSpec& episode = {}) : episode_(episode) {}
  void reset() { lost_steps_ = 0; }
  // Feeds one step; returns true when the episode is terminated (count exceeds W).
  bool update(bool in_view, double error_m);
  int lost_steps() const { return lost_steps_; }
  bool terminated() const { return lost_steps_ > episode_.patience_steps; }

 private:
  EpisodeSpec episode_;
  int lost_steps_ = 0;  // steps, consecutive
};

}  // namespace avt
