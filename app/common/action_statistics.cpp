#include "app/common/action_statistics.h"

#include "engine/io/csv_writer.h"

namespace avt {

const char* to_string(EpisodePhase phase) {
  switch (phase) {
    case EpisodePhase::Approach: return "approach";
    case EpisodePhase::Tracking: return "tracking";
    case EpisodePhase::Lost: return "lost";
  }
  return "?";
}

namespace {
constexpr std::array<EpisodePhase, kPhaseCount> kPhases = {EpisodePhase::Approach, EpisodePhase::Tracking,
                                                           EpisodePhase::Lost};
}  // namespace

void ActionStatistics::remember(const StepResult& result) {
  last_in_view_ = result.info.in_view;
  if (result.info.in_view && result.info.error_m <= kTrackingToleranceM) reached_ = true;
}

void ActionStatistics::start_episode(const StepResult& reset) {
  reached_ = false;
  remember(reset);
}

EpisodePhase ActionStatistics::phase_of_last() const {
  if (!last_in_view_) return EpisodePhase::Lost;
  return reached_ ? EpisodePhase::Tracking : EpisodePhase::Approach;
}

void ActionStatistics::record(const StepResult& step, int action) {
  // The decision was made from the previous observation, so it is counted in that one's phase.
  if (action >= 0 && action < kActionCount) ++counts_[index(phase_of_last())][action];
  else ++unbinned_;
  remember(step);
}

long ActionStatistics::phase_steps(EpisodePhase phase) const {
  long n = 0;
  for (long c : counts_[index(phase)]) n += c;
  return n;
}

long ActionStatistics::action_steps(int action) const {
  long n = 0;
  for (EpisodePhase p : kPhases) n += count(p, action);
  return n;
}

long ActionStatistics::steps() const {
  long n = 0;
  for (EpisodePhase p : kPhases) n += phase_steps(p);
  return n;
}

double ActionStatistics::share(EpisodePhase phase, int action) const {
  const long n = phase_steps(phase);
  return n > 0 ? static_cast<double>(count(phase, action)) / static_cast<double>(n) : 0.0;
}

double ActionStatistics::share(int action) const {
  const long n = steps();
  return n > 0 ? static_cast<double>(action_steps(action)) / static_cast<double>(n) : 0.0;
}

void ActionStatistics::write_csv(const std::filesystem::path& path) const {
  std::vector<std::string> header = {"action"};
  for (EpisodePhase p : kPhases) {
    header.push_back(std::string(to_string(p)) + "_count");
    header.push_back(std::string(to_string(p)) + "_share");
  }
  header.insert(header.end(), {"all_count", "all_share"});
  CsvWriter csv(path, header);
  for (int a = 0; a < kActionCount; ++a) {
    std::vector<std::string> row = {std::to_string(a)};
    for (EpisodePhase p : kPhases) {
      row.push_back(std::to_string(count(p, a)));
      row.push_back(csv_number(share(p, a)));
    }
    row.push_back(std::to_string(action_steps(a)));
    row.push_back(csv_number(share(a)));
    csv.write_row(row);
  }
  csv.close();
}

nlohmann::json ActionStatistics::summary() const {
  nlohmann::json phases = nlohmann::json::object();
  for (EpisodePhase p : kPhases) {
    nlohmann::json counts = nlohmann::json::array(), shares = nlohmann::json::array();
    for (int a = 0; a < kActionCount; ++a) counts.push_back(count(p, a)), shares.push_back(share(p, a));
    phases[to_string(p)] = {{"steps", phase_steps(p)}, {"counts", counts}, {"shares", shares}};
  }
  nlohmann::json counts = nlohmann::json::array(), shares = nlohmann::json::array();
  int most_chosen = -1;
  for (int a = 0; a < kActionCount; ++a) {
    counts.push_back(action_steps(a));
    shares.push_back(share(a));
    if (action_steps(a) > 0 && (most_chosen < 0 || action_steps(a) > action_steps(most_chosen))) most_chosen = a;
  }
  return {{"steps", steps()},
          {"unbinned", unbinned_},
          {"tracking_tolerance_m", kTrackingToleranceM},
          {"phases", phases},
          {"all", {{"steps", steps()}, {"counts", counts}, {"shares", shares}}},
          {"most_chosen", most_chosen}};
}

}  // namespace avt
