#include "app/eval/metrics.h"

#include <cmath>

namespace avt {

Aggregate aggregate(const std::vector<EpisodeRow>& rows) {
  Aggregate a;
  a.episodes = static_cast<int>(rows.size());
  if (rows.empty()) return a;
  for (const EpisodeRow& r : rows) {
    a.ael += r.length;
    a.aer += r.episode_return;
    a.decisions_per_s += r.decisions_per_s;
    a.env_steps_per_s += r.env_steps_per_s;
    a.truncated_share += r.truncated ? 1 : 0;
  }
  const double n = static_cast<double>(rows.size());
  a.ael /= n;
  a.aer /= n;
  a.decisions_per_s /= n;
  a.env_steps_per_s /= n;
  a.truncated_share /= n;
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

}  // namespace avt
