#pragma once
// `avt experiment NAME --merge`: folds OUT/shards/K-of-N (all N shards of the same experiment
// file and options) into the layout of an unsharded run in OUT.
#include <filesystem>

#include "app/experiment/experiment_plan.h"

namespace avt {

// Merges every row (evaluations through merge_evaluation, studies by copying the folder of
// the shard that ran them) and writes the experiment report. InputError, naming the shard
// file at fault, when a shard is missing, unfinished or from other inputs. Returns 0.
int merge_experiment(const ExperimentOptions& options, const Experiment& experiment, const std::filesystem::path& out);

}  // namespace avt
