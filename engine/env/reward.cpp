#include "engine/env/reward.h"

namespace avt {

double step_reward(const EpisodeSpec& episode, bool in_view, double error_m) {
  const double visible = in_view ? episode.in_view_reward : episode.out_of_view_reward;
  return visible - episode.lambda * error_m;
}

bool DelayedEnding::update(bool in_view, double error_m) {
  const bool lost = !in_view || error_m > episode_.lost_distance_m;
  lost_steps_ = lost ? lost_steps_ + 1 : 0;
  return lost_steps_ > episode_.patience_steps;
}

}  // namespace avt
