#pragma once
// The run folder's two tables, resumable (resumable_csv.h): log.csv, one row per training
// episode, and eval.csv, one row per held-out evaluation. They also feed the curves.
#include <filesystem>
#include <string>

#include "app/eval/metrics.h"
#include "app/train/resumable_csv.h"
#include "app/train/training_plots.h"

namespace avt {

// One training episode (log.csv).
struct EpisodeLogRow {
  int episode = 0;          // index from 0
  std::string target;       // library model (or scene name)
  int length = 0;           // steps
  double episode_return = 0;
  double mean_max_q = 0;    // mean over decisions of max_a Q(s, a)
  double loss = 0;          // mean TD loss of the episode's updates (NaN: none)
  double epsilon = 0;       // exploration used
  long env_steps = 0;       // steps so far, warm-up included
  long updates = 0;         // Adam steps so far
  double wall_s = 0;        // s since the run began (earlier parts included)
};

class TrainingLog {
 public:
  // Keeps the rows of episodes before `first_episode` from an earlier, resumed part.
  TrainingLog(const std::filesystem::path& folder, int first_episode);
  void write_episode(const EpisodeLogRow& row);
  // The held-out evaluation after `episode` episodes.
  void write_eval(int episode, const Aggregate& held_out, double wall_s);
  // Paper Fig. 14 curves of everything logged so far.
  TrainingCurves curves(const std::string& title) const;
  void close();

 private:
  ResumableCsv episodes_;
  ResumableCsv evals_;
};

}  // namespace avt
