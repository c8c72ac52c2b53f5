#pragma once
// `avt experiment NAME --slurm`: the experiment as Slurm jobs. Each training job is one task;
// the evaluation rows form one job array per row group (the rows that need no training, and
// the rows of each training, which wait for it with afterok); a final job merges the shards.
// Every task is `avt experiment` itself with --shard / --row-group / --train-job, so a task
// that is preempted and requeued resumes from the rows, episodes and checkpoints it wrote.
#include <filesystem>
#include <string>
#include <vector>

#include "app/experiment/experiment_plan.h"

namespace avt {

struct SlurmJob {
  std::string name;                // file stem in OUT/slurm and the job-name suffix
  std::string purpose;             // one line for the plan
  std::vector<std::string> after;  // jobs (by name) that must end well first (afterok)
  int array_tasks = 0;             // tasks of a job array (0: one plain task)
  std::string script;              // the sbatch script
};

// Where the scripts point: the avt binary, the working folder and the asset library, all
// absolute, so that they run from any node that sees the same shared filesystem.
struct SlurmSite {
  std::filesystem::path avt_binary;
  std::filesystem::path working_dir;
  std::filesystem::path asset_dir;
};

// The jobs in submission (dependency) order.
std::vector<SlurmJob> slurm_jobs(const ExperimentOptions& options, const Experiment& experiment,
                                 const std::filesystem::path& out, const SlurmSite& site);

// Writes OUT/slurm/NAME.sbatch and submits them with sbatch (--dry-run: prints the plan and
// the scripts instead, writing nothing). With --wait it returns when the merge job ends, with
// its exit code. Submitted job IDs go to OUT/slurm/jobs.txt.
int run_slurm_plan(const ExperimentOptions& options, const Experiment& experiment, const std::filesystem::path& out);

}  // namespace avt
