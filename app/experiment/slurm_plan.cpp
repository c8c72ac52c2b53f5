#include "app/experiment/slurm_plan.h"

#include <cstdio>
#include <cstdlib>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"

namespace avt {

namespace {

// What one task needs (measured, docs/cluster.md): an evaluation runs on one core in under
// 1 GB; a training holds a 50,000-frame replay buffer and LibTorch in about 3 GB.
constexpr int kEvalMemoryGb = 4;
constexpr int kTrainMemoryGb = 8;

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The `avt experiment` arguments every task shares: the same file, options and output folder.
std::string common_arguments(const ExperimentOptions& o, const SlurmSite& site, const std::filesystem::path& out) {
  std::string args = "experiment " + quoted(o.name) + " --folder " +
                     quoted(std::filesystem::absolute(site.working_dir / o.folder).lexically_normal().string()) +
                     " --out " + quoted(out.string());
  if (o.quick) args += " --quick";
  if (o.max_repeats > 0) args += " --max-repeats " + std::to_string(o.max_repeats);
  return args;
}

std::string script(const ExperimentOptions& o, const SlurmSite& site, const std::filesystem::path& out,
                   const SlurmJob& job, int memory_gb, const std::string& arguments) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# avt experiment " << o.name << ": " << job.purpose << "\n"
    << "#SBATCH --job-name=avt-" << o.name << "-" << job.name << "\n";
  if (job.array_tasks > 0) s << "#SBATCH --array=1-" << job.array_tasks << "\n";
  s << "#SBATCH --cpus-per-task=1\n"
    << "#SBATCH --mem=" << memory_gb << "G\n"
    << "#SBATCH --time=" << (o.time.empty() ? kDefaultSlurmTime : o.time) << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  // Requeued after preemption, the task reruns the same command, which resumes.
  s << "#SBATCH --requeue\n#SBATCH --open-mode=append\n"
    << "#SBATCH --chdir=" << site.working_dir.string() << "\n"
    << "#SBATCH --output=" << (out / "slurm" / "logs" / (job.name + (job.array_tasks > 0 ? "_%a" : "") + ".log")).string()
    << "\n"
    << "set -euo pipefail\n"
    << "export AVT_ASSET_DIR=" << quoted(site.asset_dir.string()) << "\n"
    // A task keeps to the cores it was given: LibTorch, Mesa's llvmpipe and OpenCV would
    // otherwise each start a thread per core of the node.
    << "export AVT_TORCH_THREADS=${SLURM_CPUS_PER_TASK:-1}\n"
    << "export LP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}\n"
    << "export OPENCV_FOR_THREADS_NUM=${SLURM_CPUS_PER_TASK:-1}\n"
    << "exec " << quoted(site.avt_binary.string()) << " " << common_arguments(o, site, out) << arguments << "\n";
  return s.str();
}

std::string rows_text(const Experiment& experiment, const std::string& group) {
  std::string rows;
  long episodes = 0;
  for (const ExperimentRow& row : experiment.rows)
    if (row_group(row) == group) {
      rows += (rows.empty() ? "" : ", ") + row.folder.substr(0, 2);
      episodes += row.study.empty() ? row.units : 0;
    }
  return "rows " + rows + " (" + std::to_string(episodes) + " episodes)";
}

std::string dependency(const std::vector<std::string>& after, const std::vector<std::pair<std::string, std::string>>& ids) {
  std::string text;
  for (const std::string& name : after)
    for (const auto& [job, id] : ids)
      if (job == name) text += ":" + id;
  return text.empty() ? "" : "--dependency=afterok" + text + " --kill-on-invalid-dep=yes ";
}

// Runs a command and returns what it printed; runtime_error naming it when it fails.
std::string run_and_read(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  const int status = pclose(pipe);
  if (status != 0) throw std::runtime_error(command + " failed: " + output);
  return output;
}

// The job ID in what `sbatch --parsable` printed ("ID" or "ID;cluster", maybe after warnings).
std::string job_id(const std::string& printed) {
  static const std::regex line(R"((^|\n)(\d+)(;[^\n]*)?\s*$)");
  std::smatch match;
  if (!std::regex_search(printed, match, line)) throw std::runtime_error("sbatch printed no job ID: " + printed);
  return match[2];
}

}  // namespace

std::vector<SlurmJob> slurm_jobs(const ExperimentOptions& o, const Experiment& experiment,
                                 const std::filesystem::path& out, const SlurmSite& site) {
  std::vector<SlurmJob> jobs;
  std::vector<std::string> evaluations;
  for (const TrainingJob& training : experiment.training) {
    SlurmJob job{"train_" + training.id,
                 "training \"" + training.id + "\" (" + std::to_string(training.options.episodes) + " episodes) into " +
                     training.options.out,
                 {}, 0, ""};
    job.script = script(o, site, out, job, kTrainMemoryGb, " --train-job " + quoted(training.id));
    jobs.push_back(job);
  }
  for (const std::string& group : row_groups(experiment)) {
    const bool untrained = group == kUntrainedGroup;
    SlurmJob job{"eval_" + group,
                 "evaluation shards (task K runs shard K/" + std::to_string(o.shards) + ") of " + rows_text(experiment, group),
                 untrained ? std::vector<std::string>{} : std::vector<std::string>{"train_" + group}, o.shards, ""};
    job.script = script(o, site, out, job, kEvalMemoryGb,
                        " --shard ${SLURM_ARRAY_TASK_ID}/" + std::to_string(o.shards) + " --row-group " + quoted(group));
    evaluations.push_back(job.name);
    jobs.push_back(job);
  }
  SlurmJob merge{"merge", "merges the shards into " + (out / "report.md").string(), evaluations, 0, ""};
  merge.script = script(o, site, out, merge, kEvalMemoryGb, " --merge");
  jobs.push_back(merge);
  return jobs;
}

int run_slurm_plan(const ExperimentOptions& requested, const Experiment& experiment,
                   const std::filesystem::path& out_given) {
  ExperimentOptions o = requested;
  if (o.shards == 0) o.shards = kDefaultSlurmShards;
  const SlurmSite site{std::filesystem::read_symlink("/proc/self/exe"), std::filesystem::current_path(),
                       std::filesystem::absolute(asset_dir()).lexically_normal()};
  const std::filesystem::path out = std::filesystem::absolute(out_given).lexically_normal();
  const std::filesystem::path folder = out / "slurm";
  const std::vector<SlurmJob> jobs = slurm_jobs(o, experiment, out, site);

  // The plan, in the order the jobs are submitted.
  std::printf("Slurm plan for %s: %zu jobs, %d shards per evaluation group; scripts in %s\n", o.name.c_str(),
              jobs.size(), o.shards, folder.string().c_str());
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const SlurmJob& job = jobs[i];
    std::string after;
    for (const std::string& name : job.after) after += (after.empty() ? "" : ", ") + name;
    std::printf("  %zu. %-16s %-18s %-32s %s\n", i + 1, job.name.c_str(),
                job.array_tasks > 0 ? ("array of " + std::to_string(job.array_tasks)).c_str() : "1 task",
                after.empty() ? "starts at once" : ("after " + after).c_str(), job.purpose.c_str());
  }
  if (o.dry_run) {
    // The submissions, with each job's ID standing for what sbatch would print.
    std::vector<std::pair<std::string, std::string>> placeholders;
    std::printf("\nSubmitted in this order (each ID from `sbatch --parsable`):\n");
    for (const SlurmJob& job : jobs) {
      std::printf("  %s=$(sbatch --parsable %s%s%s)\n", job.name.c_str(), dependency(job.after, placeholders).c_str(),
                  &job == &jobs.back() && o.wait ? "--wait " : "", (folder / (job.name + ".sbatch")).string().c_str());
      placeholders.emplace_back(job.name, "$" + job.name);
    }
    for (const SlurmJob& job : jobs)
      std::printf("\n--- %s ---\n%s", (folder / (job.name + ".sbatch")).string().c_str(), job.script.c_str());
    std::printf("\n(dry run: nothing written, nothing submitted)\n");
    return 0;
  }

  std::filesystem::create_directories(folder / "logs");
  for (const SlurmJob& job : jobs) write_file_atomically(folder / (job.name + ".sbatch"), job.script);
  std::vector<std::pair<std::string, std::string>> ids;  // job name -> Slurm job ID
  std::string listing;
  for (std::size_t i = 0; i + 1 < jobs.size(); ++i) {
    const std::string printed = run_and_read("sbatch --parsable " + dependency(jobs[i].after, ids) +
                                             quoted((folder / (jobs[i].name + ".sbatch")).string()));
    ids.emplace_back(jobs[i].name, job_id(printed));
    listing += "    " + jobs[i].name + " " + ids.back().second + "\n";
    std::printf("submitted %s: job %s\n", jobs[i].name.c_str(), ids.back().second.c_str());
  }
  // The merge goes last; --wait makes sbatch return when it ends, with its exit code.
  const SlurmJob& merge = jobs.back();
  const std::string submit = "sbatch --parsable " + dependency(merge.after, ids) + (o.wait ? "--wait " : "") +
                             quoted((folder / (merge.name + ".sbatch")).string());
  if (!o.wait) {
    const std::string id = job_id(run_and_read(submit));
    listing += "    merge " + id + "\n";
    write_file_atomically(folder / "jobs.txt", listing);
    std::printf("submitted merge: job %s; follow with: avt experiment %s --status --out %s\n", id.c_str(),
                o.name.c_str(), out.string().c_str());
    return 0;
  }
  write_file_atomically(folder / "jobs.txt", listing + "    merge (submitted with --wait)\n");
  std::printf("submitted merge; waiting for it to end\n");
  std::fflush(stdout);
  const int status = std::system(submit.c_str());
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  std::printf(code == 0 ? "%s: merged -> %s\n" : "%s: the merge job failed (see %s and the logs beside it)\n",
              o.name.c_str(), code == 0 ? (out / "report.md").string().c_str() : folder.string().c_str());
  return code == 0 ? 0 : 1;
}

}  // namespace avt
