#pragma once
// `avt experiment NAME`: reruns one of the paper's tables from scenes/experiments/NAME.json,
// one evaluation per row, and writes a combined report beside the paper's figures.
#include <CLI/CLI.hpp>
#include <string>

namespace avt {

struct ExperimentOptions {
  std::string name;                          // table2, table3, ... (scenes/experiments/NAME.json)
  std::string folder = "scenes/experiments"; // where experiment files live
  std::string out;                           // default out/experiments/NAME
  bool quick = false;                        // fewer repeats, shorter episodes
  bool fresh = false;                        // rerun rows that already finished
  int max_repeats = 0;                       // caps every row's repeats (0: as in the file)
};

void add_experiment_command(CLI::App& app, ExperimentOptions& options);
int experiment_command(const ExperimentOptions& options);

}  // namespace avt
