#include "app/eval/metrics.h"

#include <cmath>

namespace avt {

Aggregate aggregate(const std::vector<EpisodeRow>& rows) {
  Aggregate a;
  a.episodes = static_cast<int>(rows.size());
  if (rows.empty()) return a;
  // Speeds are all decisions over all the time they took, not a mean of per-episode rates:
  // PBVS decides almost for free once its tracker is lost, so short lost episodes would
  // otherwise dominate the mean.
  double steps = 0, agent_s = 0, env_s = 0;
  for (const EpisodeRow& r : rows) {
    a.ael += r.length;
    a.aer += r.episode_return;
    steps += r.length;
    if (r.decisions_per_s > 0) agent_s += r.length / r.decisions_per_s;
    if (r.env_steps_per_s > 0) env_s += r.length / r.env_steps_per_s;
    a.truncated_share += r.truncated ? 1 : 0;
  }
  const double n = static_cast<double>(rows.size());
  a.ael /= n;
  a.aer /= n;
  a.decisions_per_s = agent_s > 0 ? steps / agent_s : 0;
  a.env_steps_per_s = env_s > 0 ? steps / env_s : 0;
  a.truncated_share /= n;
  // Results written before the fuel columns have no delta-v: the aggregate says so.
  a.fuel_known = true;
  for (const EpisodeRow& r : rows) {
    a.fuel_known = a.fuel_known && r.fuel_known;
    a.delta_v_mps += r.delta_v_mps / n;
    a.propellant_kg += r.propellant_kg / n;
  }
  a.pointing_known = true;
  for (const EpisodeRow& r : rows) {
    a.pointing_known = a.pointing_known && r.pointing_known;
    a.pointing_error_deg += r.pointing_error_deg / n;
  }
  for (const EpisodeRow& r : rows) {
    a.ael_std += (r.length - a.ael) * (r.length - a.ael);
    a.aer_std += (r.episode_return - a.aer) * (r.episode_return - a.aer);
  }
  a.ael_std = std::sqrt(a.ael_std / n);
  a.aer_std = std::sqrt(a.aer_std / n);
  return a;
}

std::map<std::string, Aggregate> aggregate_by_target(const std::vector<EpisodeRow>& rows) {
  std::map<std::string, std::vector<EpisodeRow>> grouped;
  for (const EpisodeRow& r : rows) grouped[r.target].push_back(r);
  std::map<std::string, Aggregate> result;
  for (const auto& [target, group] : grouped) result[target] = aggregate(group);
  return result;
}

std::map<std::string, ActionStatistics> actions_by_target(const std::vector<EpisodeRow>& rows) {
  std::map<std::string, ActionStatistics> by_target;
  for (const EpisodeRow& r : rows) {
    ActionStatistics& s = by_target[r.target];
    for (int p = 0; p < kPhaseCount; ++p)
      for (int a = 0; a < kActionCount; ++a) s.add(static_cast<EpisodePhase>(p), a, r.action_counts[p][a]);
  }
  return by_target;
}

}  // namespace avt
