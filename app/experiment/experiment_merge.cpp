#include "app/experiment/experiment_merge.h"

#include <cstdio>
#include <map>
#include <optional>

#include "app/eval/eval_merge.h"
#include "app/eval/shard.h"
#include "app/experiment/experiment_report.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

// A study row: the one shard that owned it ran it whole; its folder is copied as it is.
nlohmann::json merge_study_row(const ExperimentRow& row, const std::vector<std::filesystem::path>& shards,
                               const std::string& fingerprint, const std::filesystem::path& out) {
  std::filesystem::path source;
  for (const std::filesystem::path& shard : shards)
    if (require_shard_marker(shard / row.folder, fingerprint).units > 0) source = shard / row.folder;
  if (source.empty())
    throw InputError((shards.front() / row.folder).string(), "units", "no shard ran this study: rerun its shards");
  const std::filesystem::path target = out / row.folder;
  std::filesystem::remove_all(target);
  std::filesystem::copy(source, target, std::filesystem::copy_options::recursive);
  std::filesystem::remove(target / "shard.json");
  const nlohmann::json summary = nlohmann::json::parse(file_bytes(target / "summary.json"), nullptr, false);
  if (!summary.is_object()) throw InputError((source / "summary.json").string(), "", "is missing or not JSON");
  return summary;
}

// Whether every shard finished this row with these inputs (a marker of other inputs is an
// error even here: those results must not be mixed in).
bool row_finished(const std::vector<std::filesystem::path>& parts, const std::string& fingerprint) {
  for (const std::filesystem::path& part : parts) {
    const std::optional<ShardMarker> marker = read_shard_marker(part);
    if (!marker) return false;
    require_shard_marker(part, fingerprint);
  }
  return true;
}

}  // namespace

int merge_experiment(const ExperimentOptions& o, const Experiment& experiment, const std::filesystem::path& out) {
  const std::vector<std::filesystem::path> shards = complete_shard_set(out);
  std::vector<nlohmann::json> summaries;
  std::map<std::string, double> wall_s;  // per shard, over its rows
  // With --partial, the report covers the finished rows only and names the rest.
  Experiment merged = experiment;
  merged.rows.clear();
  for (const ExperimentRow& row : experiment.rows) {
    std::vector<std::filesystem::path> parts;
    for (const std::filesystem::path& shard : shards) parts.push_back(shard / row.folder);
    if (o.partial && !row_finished(parts, experiment.fingerprint)) {
      merged.unfinished.push_back(row.label + (row.condition.empty() ? "" : ", " + row.condition) + " (" +
                                  row.folder + ")");
      continue;
    }
    std::fprintf(stderr, "merging %s (%s, %s) from %zu shards\n", row.folder.c_str(), row.label.c_str(),
                 row.eval.actuator.c_str(), shards.size());
    for (const std::filesystem::path& part : parts)
      wall_s[part.parent_path().filename().string()] += require_shard_marker(part, experiment.fingerprint).wall_s;
    merged.rows.push_back(row);
    if (row.study == "motion") {
      summaries.push_back(merge_study_row(row, shards, experiment.fingerprint, out));
      continue;
    }
    EvalOptions eval = row.eval;
    eval.unit_offset = row.unit_offset;
    summaries.push_back(merge_evaluation(eval, parts, experiment.fingerprint));
  }
  nlohmann::json per_shard = nlohmann::json::array();
  for (const std::filesystem::path& shard : shards)
    per_shard.push_back({{"shard", shard.filename().string()}, {"wall_s", wall_s[shard.filename().string()]}});
  if (merged.rows.empty())
    throw InputError((shards.front()).string(), "finished", "no row has finished in every shard yet (see --status)");
  write_experiment_report(o, merged, summaries, out, per_shard);
  std::printf("%s: merged %zu rows from %zu shards%s -> %s\n", o.name.c_str(), summaries.size(), shards.size(),
              merged.unfinished.empty() ? "" : (", " + std::to_string(merged.unfinished.size()) + " unfinished").c_str(),
              (out / "report.md").string().c_str());
  return 0;
}

}  // namespace avt
