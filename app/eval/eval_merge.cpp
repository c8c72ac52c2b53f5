#include "app/eval/eval_merge.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "app/eval/eval_plots.h"
#include "app/eval/eval_report.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

struct ShardPart {
  std::filesystem::path folder;
  ShardMarker marker;
  nlohmann::json summary;           // the shard's own summary.json
  std::vector<EpisodeRow> rows;     // its episodes
};

ShardPart read_part(const std::filesystem::path& folder, const std::string& fingerprint) {
  ShardPart part{folder, require_shard_marker(folder, fingerprint), {}, {}};
  const std::filesystem::path summary = folder / "summary.json";
  part.summary = nlohmann::json::parse(file_bytes(summary), nullptr, false);
  if (!part.summary.is_object()) throw InputError(summary.string(), "", "is missing or not JSON");
  part.rows = read_results_csv(folder / "results.csv");
  return part;
}

}  // namespace

nlohmann::json merge_evaluation(const EvalOptions& requested, const std::vector<std::filesystem::path>& shard_folders,
                                const std::string& fingerprint) {
  const EvalOptions o = resolved_options(requested);
  std::vector<ShardPart> parts;
  for (const std::filesystem::path& folder : shard_folders) parts.push_back(read_part(folder, fingerprint));

  // Every episode of the protocol, exactly once, with the protocol's seed.
  const std::vector<std::string> targets = evaluation_targets(o);
  std::map<std::pair<std::string, int>, std::pair<EpisodeRow, std::size_t>> found;  // -> (row, part)
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (const EpisodeRow& row : parts[p].rows)
      if (!found.emplace(std::make_pair(row.target, row.repeat), std::make_pair(row, p)).second)
        throw InputError((parts[p].folder / "results.csv").string(), row.target + " #" + std::to_string(row.repeat),
                         "is also in " + (parts[found.at({row.target, row.repeat}).second].folder / "results.csv").string());
  EvalResult result;
  result.options = requested;
  result.agent_name = parts.front().summary.value("agent_name", "");
  result.perturbations = parts.front().summary.value("perturbations", "");
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (int repeat = 0; repeat < o.repeats; ++repeat) {
      const auto it = found.find({targets[t], repeat});
      const std::size_t owner = static_cast<std::size_t>(episode_unit(o, t, repeat) % static_cast<long>(parts.size()));
      if (it == found.end() || it->second.first.seed != evaluation_seed(o.seed, t, repeat))
        throw InputError((parts[owner].folder / "results.csv").string(), targets[t] + " #" + std::to_string(repeat),
                         it == found.end() ? "is missing from every shard" : "was run with another seed");
      result.rows.push_back(it->second.first);
      found.erase(it);
    }
  if (!found.empty())
    throw InputError((parts[found.begin()->second.second].folder / "results.csv").string(), found.begin()->first.first,
                     "holds an episode outside this protocol");
  result.planned_episodes = static_cast<int>(result.rows.size());

  // The plotted episodes' traces and the frame strip come from the shards that ran them.
  std::filesystem::path strip;
  nlohmann::json shards = nlohmann::json::array();
  for (const ShardPart& part : parts) {
    for (EpisodeTrace& trace : read_traces_csv(part.folder / "traces.csv")) result.traces.push_back(std::move(trace));
    if (std::filesystem::exists(part.folder / "frames.png")) strip = part.folder / "frames.png";
    const Aggregate a = aggregate(part.rows);
    result.wall_s += part.marker.wall_s;
    shards.push_back({{"shard", part.marker.shard}, {"episodes", a.episodes}, {"wall_s", part.marker.wall_s},
                      {"decisions_per_s", a.decisions_per_s}, {"env_steps_per_s", a.env_steps_per_s}});
  }
  std::sort(result.traces.begin(), result.traces.end(),
            [](const EpisodeTrace& a, const EpisodeTrace& b) { return a.episode < b.episode; });

  // The unsharded layout, in the same order run_evaluation writes it.
  const std::filesystem::path out(o.out);
  create_output_folder(out);
  write_results_csv(result.rows, out / "results.csv");
  write_traces_csv(result.traces, out / "traces.csv");
  nlohmann::json summary = eval_summary_json(result);
  summary["shards"] = shards;
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  write_eval_plots(result, out);
  if (!strip.empty()) copy_file_atomically(strip, out / "frames.png");
  write_eval_report(result, out / "report.md");
  write_file_atomically(out / "protocol.json", nlohmann::json{{"fingerprint", evaluation_fingerprint(o)}}.dump() + "\n");
  return summary;
}

}  // namespace avt
