#pragma once
// `avt experiment NAME`: reruns one of the paper's tables from scenes/experiments/NAME.json,
// one evaluation per row, and writes a combined report beside the paper's figures. The same
// command runs one shard of it (--shard K/N), merges the shards (--merge), reports progress
// (--status) or spreads it over a Slurm cluster (--slurm).
#include <CLI/CLI.hpp>
#include <string>

namespace avt {

inline constexpr int kDefaultSlurmShards = 4;
inline constexpr const char* kDefaultSlurmTime = "24:00:00";

struct ExperimentOptions {
  std::string name;                          // table2, table3, ... (scenes/experiments/NAME.json)
  std::string folder = "scenes/experiments"; // where experiment files live
  std::string out;                           // default out/experiments/NAME
  bool quick = false;                        // fewer repeats, shorter episodes
  bool fresh = false;                        // rerun rows that already finished
  int max_repeats = 0;                       // caps every row's repeats (0: as in the file)

  // Splitting the work (app/eval/shard.h).
  std::string shard;                         // "K/N": only shard K's units, into OUT/shards/K-of-N
  std::string row_group;                     // "untrained" or a training ID: only those rows, no training
  std::string train_job;                     // run only this training job (into OUT/train_ID)
  bool merge = false;                        // fold OUT/shards into OUT's usual layout
  bool partial = false;                      // with merge: only the rows every shard finished
  bool status = false;                       // print what has finished, run nothing

  // Slurm (app/experiment/slurm_plan.h).
  bool slurm = false;                        // write sbatch scripts into OUT/slurm and submit them
  int shards = 0;                            // array tasks per evaluation group (0: kDefaultSlurmShards)
  std::string partition;                     // sbatch --partition ("" : the cluster's default)
  std::string time;                          // sbatch --time of every job ("" : kDefaultSlurmTime)
  bool dry_run = false;                      // print the plan and scripts, submit nothing
  bool wait = false;                         // with --slurm: return when the merge job has ended
};

void add_experiment_command(CLI::App& app, ExperimentOptions& options);
int experiment_command(const ExperimentOptions& options);

}  // namespace avt
