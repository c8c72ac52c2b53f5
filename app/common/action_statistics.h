#pragma once
// Which discrete actions an agent chose, per episode phase: what `avt run` writes to
// actions.csv / actions.png / summary.json, and what the studio's statistics count.
//
// A decision belongs to the phase of the observation it was made from:
//   - lost:     the target is out of view;
//   - approach: in view, and not yet within kTrackingToleranceM of r* in this episode;
//   - tracking: in view, once it has been within kTrackingToleranceM of r*.
// Continuous actions (and steps without a discrete action) are counted apart, not binned.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/env/action_set.h"
#include "engine/env/observation.h"

namespace avt {

enum class EpisodePhase { Approach, Tracking, Lost };
inline constexpr int kPhaseCount = 3;
const char* to_string(EpisodePhase phase);

class ActionStatistics {
 public:
  static constexpr double kTrackingToleranceM = 1.0;  // m, |p_C_T - r*| that counts as reached

  // The reset's result: the first decision is made from it, in the approach phase.
  void start_episode(const StepResult& reset);
  // The step `action` (0..10, or -1) led to; counted in the phase it was chosen in.
  void record(const StepResult& step, int action);

  long count(EpisodePhase phase, int action) const { return counts_[index(phase)][action]; }
  // Adds `n` decisions of `action` in `phase` (statistics summed from stored counts).
  void add(EpisodePhase phase, int action, long n) { counts_[index(phase)][action] += n; }
  long phase_steps(EpisodePhase phase) const;
  long action_steps(int action) const;  // over all phases
  long steps() const;                   // binned decisions, all phases
  long unbinned() const { return unbinned_; }
  // count / decisions of that phase (all phases when `phase` is empty); 0 with no decisions.
  double share(EpisodePhase phase, int action) const;
  double share(int action) const;

  // actions.csv: one row per action with count and share per phase and over all.
  void write_csv(const std::filesystem::path& path) const;
  // {"steps", "unbinned", "tracking_tolerance_m", "phases": {phase: {"steps", "counts", "shares"}},
  //  "all": {...}, "most_chosen": action}
  nlohmann::json summary() const;

 private:
  static int index(EpisodePhase phase) { return static_cast<int>(phase); }
  EpisodePhase phase_of_last() const;
  void remember(const StepResult& result);

  std::array<std::array<long, kActionCount>, kPhaseCount> counts_{};
  long unbinned_ = 0;
  bool last_in_view_ = false;  // the observation the next decision is made from
  bool reached_ = false;       // within kTrackingToleranceM of r* at some step of this episode
};

}  // namespace avt
