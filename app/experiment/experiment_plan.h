#pragma once
// An experiment file read into rows, trainings and work units: what `avt experiment` runs,
// shards, merges, reports the status of and submits to Slurm.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/eval/evaluation.h"
#include "app/experiment/experiment.h"
#include "app/eval/paper_reference.h"
#include "app/train/training_jobs.h"

namespace avt {

struct ExperimentRow {
  std::string label;                  // row name in the table
  std::string condition;              // the run's condition column ("" : its perturbations), e.g. "back-lit"
  EvalOptions eval;                   // the evaluation it runs (eval.out: OUT/folder)
  std::string study;                  // "" (evaluation) or "motion" (paper Fig. 16, same agent and targets)
  std::optional<PaperFigure> paper;   // the file's paper_ael/paper_aer, else the built-in tables
  bool own_scene = false;             // flies a scene of its own, not the file's base scene
  std::string folder;                 // "NN_agent_actuator_perturb", the row's folder name
  std::string training;               // the training job its agent needs ("" : none)
  long unit_offset = 0;               // number of its first work unit within its row group
  long units = 0;                     // work units: targets x repeats, or 1 for a study
};

struct Experiment {
  std::string title;
  std::vector<ExperimentRow> rows;
  std::vector<TrainingJob> training;  // trainings the rows' dqn:@ID agents need (Tables 5, 6)
  bool per_target = false;            // report each target's AEL/AER too (Table 5)
  nlohmann::json paper_per_target = nlohmann::json::object();  // {row label: {target: [AEL, AER]}}
  std::filesystem::path file;         // the experiment file
  std::string fingerprint;            // digest of the file, its base scene, --quick and --max-repeats
  std::vector<std::string> unfinished;  // rows a partial merge left out ("label, condition (folder)")
};

// The group name of rows that need no training; the other groups are training IDs.
inline constexpr const char* kUntrainedGroup = "untrained";

// OUT: --out, else out/experiments/NAME (NAME_quick with --quick).
std::filesystem::path experiment_out(const ExperimentOptions& options);

// Reads and checks NAME.json; rows' outputs go under `out`. Throws InputError naming the file.
Experiment load_experiment(const ExperimentOptions& options, const std::filesystem::path& out);

// A row's group: the training it needs, or kUntrainedGroup.
std::string row_group(const ExperimentRow& row);
// The groups that have rows: kUntrainedGroup first (when any row needs no training), then
// the training IDs in the file's order.
std::vector<std::string> row_groups(const Experiment& experiment);
// The training job named `id`; InputError naming `flag` when there is none.
const TrainingJob& training_job(const Experiment& experiment, const std::string& id, const std::string& flag);
// Work units of `row` that `shard` owns.
long owned_units(const ExperimentRow& row, const ShardSpec& shard);

}  // namespace avt
