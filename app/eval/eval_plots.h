#pragma once
// The evaluation's figures: tracking error over time, chaser and target trajectories,
// AEL per target, and a strip of chaser-camera frames with the tracker box (paper Fig. 12).
#include <filesystem>

#include "app/eval/evaluation.h"

namespace avt {

void write_eval_plots(const EvalResult& result, const std::filesystem::path& out);

}  // namespace avt
