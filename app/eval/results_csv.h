#pragma once
// The files of an evaluation that other runs read back: results.csv (one row per finished
// episode) and traces.csv (the per-step traces of the plotted episodes). Their columns are
// defined here alone; run_evaluation, the shard merge and the experiment rescoring share them.
#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app/eval/metrics.h"

namespace avt {

// Per-step trace of an episode, for the tracking-error and trajectory plots.
struct EpisodeTrace {
  int episode = 0;                   // protocol index: target index x repeats + repeat
  std::string label;                 // "target #repeat"
  std::vector<double> time_s;        // s
  std::vector<double> error_m;       // m, e
  std::vector<Eigen::Vector3d> chaser_I;  // m, chaser position in I
  std::vector<Eigen::Vector3d> target_I;  // m, target position in I
};

// results.csv's header and the cells of one row, in that header's order.
std::vector<std::string> results_header();
std::vector<std::string> results_cells(const EpisodeRow& row);

// The finished rows of a results.csv written by run_evaluation. Throws InputError naming the
// file and line when it is not one.
std::vector<EpisodeRow> read_results_csv(const std::filesystem::path& path);
// results.csv: one line per finished episode, in the order given.
void write_results_csv(const std::vector<EpisodeRow>& rows, const std::filesystem::path& path);

// The rows a killed or interrupted run left in `out` (results.csv, or the .part.csv a kill
// leaves), keyed by (target, repeat). Reading stops at a line the kill cut off.
std::map<std::pair<std::string, int>, EpisodeRow> rows_left_in(const std::filesystem::path& out);

// The per-step traces of the plotted episodes, as traces.csv holds them.
void write_traces_csv(const std::vector<EpisodeTrace>& traces, const std::filesystem::path& path);
std::vector<EpisodeTrace> read_traces_csv(const std::filesystem::path& path);

}  // namespace avt
