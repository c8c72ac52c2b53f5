#include "app/experiment/experiment_status.h"

#include <cstdio>
#include <fstream>
#include <regex>

#include "engine/io/atomic_file.h"

namespace avt {

namespace {

// Episodes written so far to a row folder's results (the .part.csv while it runs).
long episodes_written(const std::filesystem::path& folder) {
  for (const std::filesystem::path& csv : {partial_path(folder / "results.csv"), folder / "results.csv"}) {
    std::ifstream in(csv);
    if (!in) continue;
    long lines = 0;
    for (std::string line; std::getline(in, line);) lines += !line.empty();
    return std::max(0L, lines - 1);
  }
  return 0;
}

// "finished", "3 of 40 episodes" or "not started" for one row's folder in one shard.
std::string row_state(const ExperimentRow& row, const std::filesystem::path& folder, const ShardSpec& shard,
                      const std::string& fingerprint, bool* finished) {
  const std::optional<ShardMarker> marker = read_shard_marker(folder);
  *finished = marker && marker->fingerprint == fingerprint;
  if (*finished) return "finished";
  if (marker) return "finished with other inputs (rerun it)";
  if (!std::filesystem::exists(folder)) return "not started";
  if (row.study == "motion") return "running";
  return std::to_string(episodes_written(folder)) + " of " + std::to_string(owned_units(row, shard)) + " episodes";
}

std::vector<ShardSpec> shards_found(const std::filesystem::path& out) {
  static const std::regex name(R"(^(\d+)-of-(\d+)$)");
  std::vector<ShardSpec> shards;
  if (std::filesystem::is_directory(out / "shards"))
    for (const auto& entry : std::filesystem::directory_iterator(out / "shards")) {
      std::smatch match;
      const std::string folder = entry.path().filename().string();
      if (std::regex_match(folder, match, name)) shards.push_back({std::stoi(match[1]), std::stoi(match[2])});
    }
  std::sort(shards.begin(), shards.end(),
            [](const ShardSpec& a, const ShardSpec& b) { return std::pair(a.count, a.index) < std::pair(b.count, b.index); });
  return shards;
}

}  // namespace

int print_experiment_status(const ExperimentOptions& o, const Experiment& experiment, const std::filesystem::path& out) {
  std::printf("%s in %s\n", o.name.c_str(), out.string().c_str());
  for (const TrainingJob& job : experiment.training)
    std::printf("  training %-12s %s\n", job.id.c_str(),
                training_finished(job) ? "finished"
                : std::filesystem::exists(std::filesystem::path(job.options.out) / "checkpoint.avtdqn")
                    ? "running or interrupted (a checkpoint exists; it resumes)"
                    : "not started");
  const std::vector<ShardSpec> shards = shards_found(out);
  if (shards.empty()) {
    int finished = 0;
    for (const ExperimentRow& row : experiment.rows)
      finished += std::filesystem::exists(std::filesystem::path(row.eval.out) / "summary.json");
    std::printf("  unsharded: %d of %zu rows have a summary\n", finished, experiment.rows.size());
  }
  int complete_shards = 0;
  for (const ShardSpec& shard : shards) {
    int finished = 0;
    std::string unfinished;
    for (const ExperimentRow& row : experiment.rows) {
      bool done = false;
      const std::string state = row_state(row, shard_folder(out, shard) / row.folder, shard, experiment.fingerprint, &done);
      finished += done;
      if (!done) unfinished += "\n      " + row.folder + ": " + state;
    }
    complete_shards += finished == static_cast<int>(experiment.rows.size());
    std::printf("  shard %-8s %d of %zu rows finished%s\n", shard.label().c_str(), finished, experiment.rows.size(),
                unfinished.c_str());
  }
  if (!shards.empty()) {
    const int count = shards.front().count;
    std::printf("  %d of %d shards finished%s\n", complete_shards, count,
                complete_shards == count && static_cast<int>(shards.size()) == count
                    ? ("; merge with: avt experiment " + o.name + " --merge --out " + out.string()).c_str()
                    : "");
  }
  const bool merged = std::filesystem::exists(out / "report.md");
  std::printf("  report: %s\n", merged ? (out / "report.md").string().c_str() : "not written yet");
  if (std::filesystem::exists(out / "slurm" / "jobs.txt"))
    std::printf("  slurm jobs (squeue -j to follow them):\n%s", file_bytes(out / "slurm" / "jobs.txt").c_str());
  return 0;
}

}  // namespace avt
