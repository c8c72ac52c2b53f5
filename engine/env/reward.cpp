#include "engine/env/reward.h"

namespace avt {

RewardRule RewardRule::from(const EpisodeSpec& e) {
  return {e.r_star_m, e.lambda, e.in_view_reward, e.out_of_view_reward, e.fuel_weight};
}

double RewardRule::operator()(bool in_view, double error_m, double step_delta_v_mps) const {
  const double visible = in_view ? in_view_reward : out_of_view_reward;
  // Off by default: the reward keeps its bits.
  if (fuel_weight == 0) return visible - lambda * error_m;
  return visible - lambda * error_m - fuel_weight * step_delta_v_mps;
}

double step_reward(const EpisodeSpec& episode, bool in_view, double error_m, double step_delta_v_mps) {
  return RewardRule::from(episode)(in_view, error_m, step_delta_v_mps);
}

EndingRule EndingRule::from(const EpisodeSpec& e) { return {e.lost_distance_m, e.patience_steps, e.max_steps}; }

int EndingRule::next_lost_steps(int lost_steps, bool in_view, double error_m) const {
  const bool lost = !in_view || error_m > lost_distance_m;
  return lost ? lost_steps + 1 : 0;
}

}  // namespace avt
