#pragma once
// AEL, AER and speeds (paper §II-C): means over the evaluated episodes.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "app/common/action_statistics.h"

namespace avt {

// One finished episode of an evaluation, as written to results.csv.
struct EpisodeRow {
  std::string target;            // library model name
  int repeat = 0;                // repetition index
  unsigned long long seed = 0;   // episode seed
  int length = 0;                // steps
  double episode_return = 0;     // sum of rewards
  double decisions_per_s = 0;    // agent decisions per second (Agent::act only)
  double env_steps_per_s = 0;    // environment steps per second (Environment::step only)
  bool terminated = false;       // lost for more than W steps
  bool truncated = false;        // reached max_steps
  int collisions = 0;            // steps with chaser-target contact
  // Discrete actions chosen, per episode phase (approach, tracking, lost) as
  // app/common/action_statistics.h counts them; all zero in results written before they were.
  std::array<std::array<int, kActionCount>, kPhaseCount> action_counts{};
  // The chaser's spend; results written before these columns read fuel_known = false.
  double delta_v_mps = 0;        // m/s, delta-v of the episode
  double propellant_kg = 0;      // kg, its propellant by the rocket equation
  bool fuel_known = false;       // the row carries delta_v_mps and propellant_kg
  // The camera's aim; results written before this column read pointing_known = false.
  double pointing_error_deg = 0; // deg, mean over the episode's steps of the angle from z_C to the target
  bool pointing_known = false;   // the row carries pointing_error_deg
};

struct Aggregate {
  int episodes = 0;
  double ael = 0;                // mean episode length, steps
  double aer = 0;                // mean episode return
  double ael_std = 0;            // population std of the length, steps
  double aer_std = 0;            // population std of the return
  double decisions_per_s = 0;    // agent decisions per second: all decisions / all Agent::act time
  double env_steps_per_s = 0;    // environment steps per second: all steps / all Environment::step time
  double truncated_share = 0;    // share of episodes that lasted to max_steps
  double delta_v_mps = 0;        // m/s, mean delta-v per episode (when fuel_known)
  double propellant_kg = 0;      // kg, mean propellant per episode (when fuel_known)
  bool fuel_known = false;       // every row carried its delta-v
  double pointing_error_deg = 0; // deg, mean of the episodes' mean pointing errors (when pointing_known)
  bool pointing_known = false;   // every row carried its pointing error
};

Aggregate aggregate(const std::vector<EpisodeRow>& rows);
// The action statistics of these episodes (their counts summed), per target name.
std::map<std::string, ActionStatistics> actions_by_target(const std::vector<EpisodeRow>& rows);
// The same, per target name.
std::map<std::string, Aggregate> aggregate_by_target(const std::vector<EpisodeRow>& rows);

}  // namespace avt
