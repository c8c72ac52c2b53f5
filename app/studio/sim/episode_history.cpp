#include "app/studio/sim/episode_history.h"

#include "app/common/trajectory_log.h"

namespace avt {

namespace {
// The last n elements of v, copied into out (reusing its storage).
template <typename T>
void copy_tail(const std::vector<T>& v, std::size_t n, std::vector<T>& out) {
  const std::size_t start = v.size() > n ? v.size() - n : 0;
  out.assign(v.begin() + static_cast<std::ptrdiff_t>(start), v.end());
}
}  // namespace

void EpisodeHistory::clear() {
  rows_.clear();
  series_ = EpisodeSeries{};
}

void EpisodeHistory::record(const StepResult& result, int action) {
  Row row{result, action};
  row.result.observation.rgb.release();
  row.result.observation.depth_m.release();
  row.result.info.mask.release();
  rows_.push_back(std::move(row));
  const StepInfo& info = result.info;
  series_.reward.push_back(static_cast<float>(result.reward));
  series_.error_m.push_back(static_cast<float>(info.error_m));
  series_.distance_m.push_back(static_cast<float>(info.p_C_T_m.norm()));
  series_.in_view.push_back(info.in_view ? 1.0f : 0.0f);
  series_.delta_v_mps.push_back(static_cast<float>(info.delta_v_mps));
  series_.chaser_I_m.push_back(info.chaser.p_I_m.cast<float>());
  series_.target_I_m.push_back(info.targets.at(0).p_I_m.cast<float>());
}

void EpisodeHistory::copy_recent(EpisodeSeries& out, std::size_t max_samples) const {
  copy_tail(series_.reward, max_samples, out.reward);
  copy_tail(series_.error_m, max_samples, out.error_m);
  copy_tail(series_.distance_m, max_samples, out.distance_m);
  copy_tail(series_.in_view, max_samples, out.in_view);
  copy_tail(series_.delta_v_mps, max_samples, out.delta_v_mps);
  copy_tail(series_.chaser_I_m, max_samples, out.chaser_I_m);
  copy_tail(series_.target_I_m, max_samples, out.target_I_m);
}

void EpisodeHistory::write_csv(const std::filesystem::path& path) const {
  TrajectoryLog log(path);
  for (const Row& row : rows_) log.write(row.result, row.action);
  log.close();
}

}  // namespace avt
