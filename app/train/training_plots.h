#pragma once
// Training curves in the shape of paper Fig. 14: (a) episode length, (b) action values
// (mean max_a Q per episode), with the held-out evaluations' AEL beside the lengths.
#include <filesystem>
#include <string>
#include <vector>

namespace avt {

// Columns of log.csv and eval.csv that the curves use.
struct TrainingCurves {
  std::vector<double> episode, length, mean_max_q;   // one per training episode
  std::vector<double> eval_episode, eval_ael;        // one per held-out evaluation
  std::string title;                                 // e.g. "convnet rgbd, original reward"
};

// Writes `png` atomically through gnuplot; nothing when there is no row yet.
void write_training_curves(const TrainingCurves& curves, const std::filesystem::path& png);

}  // namespace avt
