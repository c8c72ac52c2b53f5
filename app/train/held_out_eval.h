#pragma once
// The periodic check of a training run: the greedy policy of a saved model on the held-out
// split, with avt eval's protocol and files (so each check is a whole evaluation folder).
#include <filesystem>

#include "app/eval/metrics.h"
#include "app/train/train_options.h"

namespace avt {

Aggregate evaluate_held_out(const TrainOptions& options, const std::filesystem::path& model,
                            const std::filesystem::path& out);

}  // namespace avt
