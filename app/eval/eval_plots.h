#pragma once
// The evaluation's figures: tracking error over time, chaser and target trajectories,
// AEL per target, a strip of chaser-camera frames with the tracker box (paper Fig. 12), and
// each target's action histogram.
#include <filesystem>

#include "app/eval/evaluation.h"

namespace avt {

void write_eval_plots(const EvalResult& result, const std::filesystem::path& out);
// actions_TARGET.png: the target's action histogram per phase, drawn by `avt run`'s code
// (app/report/action_histogram_plot.h); none for results without action counts.
std::string action_histogram_file(const std::string& target);

}  // namespace avt
