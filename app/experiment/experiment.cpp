#include "app/experiment/experiment.h"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/common/interrupt.h"
#include "app/experiment/experiment_merge.h"
#include "app/experiment/experiment_plan.h"
#include "app/experiment/experiment_report.h"
#include "app/experiment/experiment_status.h"
#include "app/experiment/slurm_plan.h"
#include "app/eval/eval_report.h"
#include "app/study/motion_study.h"
#include "app/train/trainer.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

// A row already finished with the same settings is reused, so an interrupted experiment resumes.
std::optional<nlohmann::json> finished_summary(const EvalOptions& eval) {
  const std::filesystem::path path = std::filesystem::path(eval.out) / "summary.json";
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    nlohmann::json summary = nlohmann::json::parse(std::ifstream(path));
    if (summary.at("interrupted").get<bool>() || summary.at("repeats").get<int>() != eval.repeats) return std::nullopt;
    // Another model in the same row (a retrained job, a changed selection) is a new row.
    if (summary.value("agent", eval.agent) != eval.agent) return std::nullopt;
    // An older summary averaged per-episode speeds; its episodes give the current figures.
    if (!summary.contains("speed_weighting") && summary.contains("overall")) {
      rescore_summary(summary, read_results_csv(std::filesystem::path(eval.out) / "results.csv"));
      write_file_atomically(path, summary.dump(2) + "\n");
    }
    return summary;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A Fig. 16 row: the motion-pattern study of the row's agent on the row's split.
nlohmann::json run_motion_row(const ExperimentRow& row, bool quick) {
  MotionStudyOptions m;
  m.agent = row.eval.agent;
  m.targets = row.eval.split;
  m.actuator = row.eval.actuator;
  m.scene = row.eval.scene;
  m.out = row.eval.out;
  m.quick = quick;
  run_motion_study(m);
  // The study's own summary.json: it records the options as run (--quick shortens them).
  return nlohmann::json::parse(file_bytes(std::filesystem::path(m.out) / "summary.json"));
}

// Runs one row (its shard's part when sharded); nullopt when interrupted.
std::optional<nlohmann::json> run_row(const ExperimentRow& row, const ShardSpec& shard, bool quick) {
  if (row.study == "motion") {
    if (!shard.owns(row.unit_offset)) return nlohmann::json::object();
    create_output_folder(row.eval.out);
    return run_motion_row(row, quick);
  }
  EvalOptions eval = row.eval;
  eval.shard = shard;
  eval.unit_offset = row.unit_offset;
  eval.resume = true;  // keep the episodes a killed or requeued run finished
  const EvalResult result = run_evaluation(eval);
  if (result.interrupted) return std::nullopt;
  return eval_summary_json(result);
}

// Rows a sharded run must not start: their training is neither finished nor this shard's.
void require_trainings(const Experiment& experiment, const std::vector<const ExperimentRow*>& rows,
                       const ShardSpec& shard, bool runs_own_trainings) {
  for (const ExperimentRow* row : rows) {
    if (row->training.empty()) continue;
    const TrainingJob& job = training_job(experiment, row->training, "agent");
    const std::size_t index = static_cast<std::size_t>(&job - experiment.training.data());
    if (training_finished(job) || (runs_own_trainings && shard.owns(static_cast<long>(index)))) continue;
    throw InputError(job.options.out, kFinalModelFile,
                     "row \"" + row->label + "\" needs training \"" + job.id + "\", which has not finished: run it first (`--train-job " +
                         job.id + "`, which shard " + std::to_string(index % shard.count + 1) + "/" +
                         std::to_string(shard.count) + " runs), or use --slurm, which orders the jobs");
  }
}

// The trainings this invocation runs: one --train-job, or this shard's share of all of them
// (none for a --row-group, whose trainings must have finished).
std::vector<TrainingJob> selected_trainings(const ExperimentOptions& o, const Experiment& experiment,
                                            const ShardSpec& shard) {
  std::vector<TrainingJob> trainings;
  if (!o.train_job.empty()) {
    trainings.push_back(training_job(experiment, o.train_job, "--train-job"));
  } else if (o.row_group.empty()) {
    for (std::size_t j = 0; j < experiment.training.size(); ++j)
      if (shard.owns(static_cast<long>(j))) trainings.push_back(experiment.training[j]);
  }
  return trainings;
}

// The rows this invocation runs: none for a --train-job, one group's for a --row-group.
std::vector<const ExperimentRow*> selected_rows(const ExperimentOptions& o, const Experiment& experiment) {
  std::vector<const ExperimentRow*> rows;
  for (const ExperimentRow& row : experiment.rows)
    if (o.train_job.empty() && (o.row_group.empty() || row_group(row) == o.row_group)) rows.push_back(&row);
  return rows;
}

int run_experiment(const ExperimentOptions& o, const Experiment& experiment, const std::filesystem::path& out) {
  const bool sharded = !o.shard.empty();
  const ShardSpec shard = sharded ? parse_shard(o.shard) : ShardSpec{};
  if (!o.row_group.empty() && o.row_group != kUntrainedGroup) training_job(experiment, o.row_group, "--row-group");
  if (!o.train_job.empty() && !o.row_group.empty())
    throw InputError("command line", "--train-job", "runs one training only: give it without --row-group");

  const std::vector<TrainingJob> trainings = selected_trainings(o, experiment, shard);
  const std::vector<const ExperimentRow*> rows = selected_rows(o, experiment);
  require_trainings(experiment, rows, shard, o.row_group.empty() && o.train_job.empty());

  create_output_folder(out);
  install_interrupt_handler();
  if (!run_training_jobs(trainings)) return kExitInterrupted;
  const std::filesystem::path rows_root = sharded ? shard_folder(out, shard) : out;
  std::vector<nlohmann::json> summaries;
  for (std::size_t i = 0; i < rows.size() && !interrupted(); ++i) {
    ExperimentRow row = *rows[i];
    row.eval.out = (rows_root / row.folder).string();
    std::fprintf(stderr, "[%zu/%zu] %s, %s, %s%s\n", i + 1, rows.size(), row.label.c_str(), row.eval.actuator.c_str(),
                 row.eval.perturb.c_str(), sharded ? (", shard " + shard.label()).c_str() : "");
    // A finished row is reused: by its shard marker when sharded, by its summary otherwise.
    const std::optional<ShardMarker> marker = sharded ? read_shard_marker(row.eval.out) : std::nullopt;
    if (!o.fresh && sharded && marker && marker->fingerprint == experiment.fingerprint) {
      std::fprintf(stderr, "  reusing %s\n", row.eval.out.c_str());
      continue;
    }
    if (!o.fresh && !sharded && row.study.empty())
      if (auto done = finished_summary(row.eval)) {
        std::fprintf(stderr, "  reusing %s\n", row.eval.out.c_str());
        summaries.push_back(*done);
        continue;
      }
    const auto t0 = std::chrono::steady_clock::now();
    const std::optional<nlohmann::json> summary = run_row(row, shard, o.quick);
    if (!summary) break;
    summaries.push_back(*summary);
    if (sharded) {
      create_output_folder(row.eval.out);
      const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      write_shard_marker(row.eval.out, {experiment.fingerprint, shard.label(), owned_units(row, shard), wall_s});
    }
  }
  if (interrupted()) return kExitInterrupted;
  if (sharded || !o.row_group.empty() || !o.train_job.empty()) {
    std::printf("%s: shard %s ran %zu rows%s -> %s; when every shard has finished: avt experiment %s --merge --out %s\n",
                o.name.c_str(), shard.label().c_str(), rows.size(),
                trainings.empty() ? "" : (" and " + std::to_string(trainings.size()) + " training(s)").c_str(),
                rows_root.string().c_str(), o.name.c_str(), out.string().c_str());
    return 0;
  }
  write_experiment_report(o, experiment, summaries, out);
  std::printf("%s: %zu of %zu rows -> %s\n", o.name.c_str(), summaries.size(), experiment.rows.size(),
              (out / "report.md").string().c_str());
  return 0;
}

}  // namespace

void add_experiment_command(CLI::App& app, ExperimentOptions& o) {
  CLI::App* experiment = app.add_subcommand("experiment", "Rerun a paper experiment: table2, table3, ...");
  experiment->add_option("name", o.name, "Experiment name (scenes/experiments/NAME.json)")->required();
  experiment->add_option("--out", o.out, "Output folder (default out/experiments/NAME)");
  experiment->add_option("--folder", o.folder, "Folder of experiment files")->capture_default_str();
  experiment->add_flag("--quick", o.quick, "Fewer repeats and shorter episodes, to check the plumbing in minutes");
  experiment->add_flag("--fresh", o.fresh, "Rerun rows that already finished instead of reusing them");
  experiment->add_option("--max-repeats", o.max_repeats, "Cap every row's repeats (a shorter, still full-length run)")
      ->check(CLI::Range(1, 100000));
  // Splitting the work over machines.
  experiment->add_option("--shard", o.shard, "Run only shard K of N (\"K/N\") into OUT/shards/K-of-N");
  experiment->add_option("--row-group", o.row_group,
                         "Only the rows of one group: \"untrained\", or those using training ID (runs no training)");
  experiment->add_option("--train-job", o.train_job, "Run only the training job ID (into OUT/train_ID)");
  experiment->add_flag("--merge", o.merge, "Merge OUT/shards/*-of-N into OUT's usual layout");
  experiment->add_flag("--partial", o.partial,
                       "With --merge: merge only the rows every shard has finished (a run still going, or "
                       "stopped); the report lists the others as unfinished");
  experiment->add_flag("--status", o.status, "Show which shards, rows and trainings have finished");
  experiment->add_flag("--slurm", o.slurm, "Write sbatch scripts into OUT/slurm and submit them in dependency order");
  experiment->add_option("--shards", o.shards, "With --slurm: array tasks per evaluation group (default 4)")
      ->check(CLI::Range(1, 10000));
  experiment->add_option("--partition", o.partition, "With --slurm: sbatch --partition");
  experiment->add_option("--time", o.time, "With --slurm: sbatch --time of every job (default 24:00:00)");
  experiment->add_flag("--dry-run", o.dry_run, "With --slurm: print the plan and the scripts, submit nothing");
  experiment->add_flag("--wait", o.wait, "With --slurm: return when the final merge job has ended");
}

int experiment_command(const ExperimentOptions& o) {
  const int modes = o.merge + o.status + o.slurm;
  if (modes > 1) throw InputError("command line", "--merge", "--merge, --status and --slurm are separate commands: give one");
  if (modes == 1 && (!o.shard.empty() || !o.row_group.empty() || !o.train_job.empty()))
    throw InputError("command line", "--shard", "--shard, --row-group and --train-job run work: give them without " +
                                                    std::string(o.merge ? "--merge" : o.status ? "--status" : "--slurm"));
  if (!o.slurm && (o.dry_run || o.wait || o.shards > 0 || !o.partition.empty() || !o.time.empty()))
    throw InputError("command line", o.dry_run ? "--dry-run" : o.wait ? "--wait" : o.shards > 0 ? "--shards" : o.partition.empty() ? "--time" : "--partition",
                     "applies to --slurm only (to run one shard here, give --shard K/N)");
  if (o.partial && !o.merge) throw InputError("command line", "--partial", "applies to --merge only");
  const std::filesystem::path out = experiment_out(o);
  const Experiment experiment = load_experiment(o, out);
  if (o.merge) return merge_experiment(o, experiment, out);
  if (o.status) return print_experiment_status(o, experiment, out);
  if (o.slurm) return run_slurm_plan(o, experiment, out);
  return run_experiment(o, experiment, out);
}

}  // namespace avt
