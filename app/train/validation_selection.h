#pragma once
// How every `avt train` learner keeps its selected model: each validation's row in eval.csv
// and, when it beats the best so far (validation_eval.h's rule), its snapshot copied to the
// run's selected model with selection.json saying which episode and why.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/eval/metrics.h"
#include "app/train/train_options.h"
#include "app/train/training_log.h"

namespace avt {

// `best` is {episode, ael, aer, wall_s}, or null before the first validation; it is updated
// when `validation` wins. Returns "AEL/AER" for the progress line.
std::string record_validation(const TrainOptions& options, TrainingLog& log, int episode, double wall_s,
                              const Aggregate& validation, const std::filesystem::path& snapshot,
                              const std::filesystem::path& selected, nlohmann::json& best);

}  // namespace avt
