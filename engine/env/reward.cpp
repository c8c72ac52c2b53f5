#include "engine/env/reward.h"

namespace avt {

RewardRule RewardRule::from(const EpisodeSpec& e) {
  return {e.r_star_m, e.lambda, e.in_view_reward, e.out_of_view_reward};
}

double RewardRule::operator()(bool in_view, double error_m) const {
  const double visible = in_view ? in_view_reward : out_of_view_reward;
  return visible - lambda * error_m;
}

double step_reward(const EpisodeSpec& episode, bool in_view, double error_m) {
  return RewardRule::from(episode)(in_view, error_m);
}

EndingRule EndingRule::from(const EpisodeSpec& e) { return {e.lost_distance_m, e.patience_steps, e.max_steps}; }

int EndingRule::next_lost_steps(int lost_steps, bool in_view, double error_m) const {
  const bool lost = !in_view || error_m > lost_distance_m;
  return lost ? lost_steps + 1 : 0;
}

}  // namespace avt
