#pragma once
// `avt experiment NAME --status`: which trainings, rows and shards under OUT have finished,
// read from the files the runs leave (nothing is run, no scheduler is asked).
#include <filesystem>

#include "app/experiment/experiment_plan.h"

namespace avt {

// Prints the status table to stdout. Returns 0.
int print_experiment_status(const ExperimentOptions& options, const Experiment& experiment,
                            const std::filesystem::path& out);

}  // namespace avt
