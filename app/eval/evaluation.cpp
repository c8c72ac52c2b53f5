#include "app/eval/evaluation.h"

#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/common/episode_runner.h"
#include "app/common/interrupt.h"
#include "app/common/library_scene.h"
#include "app/common/progress_line.h"
#include "app/eval/episode_observer.h"
#include "app/eval/eval_plots.h"
#include "app/eval/eval_report.h"
#include "app/eval/perturbation_list.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/env/episode_seeds.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

constexpr int kQuickRepeats = 2;
constexpr int kQuickMaxSteps = 300;
constexpr int kStripFrames = 6;  // frames in the Fig. 12-style strip

}  // namespace

std::vector<std::string> evaluation_targets(const EvalOptions& o) {
  const TargetLibrary& library = TargetLibrary::shipped();
  std::vector<std::string> names;
  if (!o.targets.empty()) {
    std::stringstream stream(o.targets);
    std::string name;
    while (std::getline(stream, name, ','))
      if (!library.find(name))
        throw InputError("command line", "--targets", "unknown model \"" + name + "\" (library: " + library.names() + ")");
      else
        names.push_back(name);
    return names;
  }
  if (o.split != "eval" && o.split != "train" && o.split != "all")
    throw InputError("command line", "--split", "must be eval, train or all (got \"" + o.split + "\")");
  for (const LibraryEntry& entry : library.split(o.split)) names.push_back(entry.name);
  return names;
}

std::string evaluation_fingerprint(const EvalOptions& requested) {
  const EvalOptions o = resolved_options(requested);
  const std::string model = o.agent.rfind("dqn:", 0) == 0 ? file_bytes(o.agent.substr(4)) : "";
  const nlohmann::json inputs = {{"agent", o.agent},       {"actuator", o.actuator}, {"split", o.split},
                                 {"targets", o.targets},   {"repeats", o.repeats},   {"perturb", o.perturb},
                                 {"seed", o.seed},         {"max_steps", o.max_steps}, {"quick", o.quick},
                                 {"scene", stable_digest(file_bytes(o.scene))}, {"model", stable_digest(model)}};
  return stable_digest(inputs.dump());
}

long episode_unit(const EvalOptions& o, std::size_t target_index, int repeat) {
  return o.unit_offset + static_cast<long>(target_index) * o.repeats + repeat;
}

EvalOptions resolved_options(EvalOptions o) {
  if (o.quick) {
    o.repeats = std::min(o.repeats, kQuickRepeats);
    o.max_steps = o.max_steps > 0 ? std::min(o.max_steps, kQuickMaxSteps) : kQuickMaxSteps;
  }
  return o;
}

EvalResult run_evaluation(EvalOptions o) {
  std::unique_ptr<Agent> agent = make_agent(o.agent);  // validates the spec before any work
  return run_evaluation(o, *agent);
}

namespace {

using EpisodeKey = std::pair<std::string, int>;  // (target, repeat)

// The protocol's base scene: the scene file with the actuator, perturbations and step limit
// of the options.
SceneSpec protocol_scene(const EvalOptions& o) {
  SceneSpec base = load_scene(o.scene);
  base.chaser.actuator = parse_actuator(o.actuator, "command line", "--actuator");
  base = with_perturbations(o.perturb, base);
  if (o.max_steps > 0) base.episode.max_steps = o.max_steps;
  return base;
}

// The episodes a resumed run keeps: those an earlier run of the same options finished in
// `out`. protocol.json names the inputs, so a resume never mixes in episodes of other options.
std::map<EpisodeKey, EpisodeRow> kept_rows(const EvalOptions& o, const std::filesystem::path& out) {
  const std::string fingerprint = evaluation_fingerprint(o);
  const std::filesystem::path protocol = out / "protocol.json";
  std::map<EpisodeKey, EpisodeRow> kept;
  const nlohmann::json earlier_protocol = nlohmann::json::parse(file_bytes(protocol), nullptr, false);
  if (o.resume && earlier_protocol.is_object() && earlier_protocol.value("fingerprint", "") == fingerprint)
    kept = rows_left_in(out);
  write_file_atomically(protocol, nlohmann::json{{"fingerprint", fingerprint}}.dump() + "\n");
  return kept;
}

// The result row of a finished episode, with its action counts per phase.
EpisodeRow episode_row(const std::string& target, int repeat, std::uint64_t seed, const EpisodeStats& stats,
                       const ActionStatistics& actions) {
  EpisodeRow row{target, repeat, seed, stats.length, stats.episode_return, stats.decisions_per_s(),
                 stats.env_steps_per_s(), stats.terminated, stats.truncated, stats.collisions, {}, 0, 0, false, 0, false};
  for (int p = 0; p < kPhaseCount; ++p)
    for (int a = 0; a < kActionCount; ++a)
      row.action_counts[p][a] = static_cast<int>(actions.count(static_cast<EpisodePhase>(p), a));
  row.delta_v_mps = stats.delta_v_mps;
  row.propellant_kg = stats.propellant_kg;
  row.fuel_known = true;
  row.pointing_error_deg = stats.pointing_error_deg;
  row.pointing_known = true;
  return row;
}

// One run of the protocol: the episodes the shard owns, target by target, each row written
// as it finishes.
class ProtocolRun {
 public:
  ProtocolRun(const EvalOptions& o, Agent& agent, EvalResult& result)
      : o_(o), agent_(agent), result_(result), out_(o.out) {}

  void run(const SceneSpec& base, const std::vector<std::string>& targets);

 private:
  void run_target(const SceneSpec& base, std::size_t t, const std::string& target);
  // False when the episode was interrupted (it is then not a result).
  bool run_episode(std::unique_ptr<Environment>& env, const SceneSpec& scene, std::size_t t, const std::string& target,
                   int repeat);
  void add_row(const EpisodeRow& row);

  const EvalOptions& o_;
  Agent& agent_;
  EvalResult& result_;
  const std::filesystem::path out_;
  std::map<EpisodeKey, EpisodeRow> kept_;
  int reused_ = 0;  // episodes taken from the earlier run
  std::unique_ptr<CsvWriter> results_;
  std::unique_ptr<ProgressLine> progress_;
};

void ProtocolRun::run(const SceneSpec& base, const std::vector<std::string>& targets) {
  // Resuming: episodes already finished with the same seeds are kept, except those the plots
  // and the frame strip trace, which are cheap to rerun and deterministic.
  kept_ = kept_rows(o_, out_);
  results_ = std::make_unique<CsvWriter>(out_ / "results.csv", results_header());
  progress_ = std::make_unique<ProgressLine>("eval " + o_.agent + " " + o_.actuator, result_.planned_episodes, "episodes");
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t t = 0; t < targets.size() && !interrupted(); ++t) run_target(base, t, targets[t]);
  progress_->finish();
  results_->close();
  if (reused_ > 0)
    std::fprintf(stderr, "  resumed %s: kept %d finished episode%s of an earlier run\n", o_.out.c_str(), reused_,
                 reused_ == 1 ? "" : "s");
  result_.interrupted = interrupted();
  result_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void ProtocolRun::run_target(const SceneSpec& base, std::size_t t, const std::string& target) {
  const SceneSpec scene = scene_with_model(base, target);
  std::unique_ptr<Environment> env;  // built on this target's first episode that runs
  for (int repeat = 0; repeat < o_.repeats && !interrupted(); ++repeat) {
    if (!o_.shard.owns(episode_unit(o_, t, repeat))) continue;
    if (!run_episode(env, scene, t, target, repeat)) break;
  }
}

bool ProtocolRun::run_episode(std::unique_ptr<Environment>& env, const SceneSpec& scene, std::size_t t,
                              const std::string& target, int repeat) {
  const int episode_index = static_cast<int>(t) * o_.repeats + repeat;
  const std::uint64_t seed = evaluation_seed(o_.seed, t, repeat);
  // Optional per-episode extras: a trace for the plots, the strip frames, a video.
  EpisodeRecording recording{episode_index < o_.plot_episodes, episode_index == 0, {}};
  if (o_.video_every > 0 && episode_index % o_.video_every == 0)
    recording.video = out_ / "videos" / (target + "_r" + std::to_string(repeat) + ".mp4");
  // A finished episode of the earlier run is kept, unless it is traced.
  if (const auto earlier = kept_.find({target, repeat});
      earlier != kept_.end() && earlier->second.seed == seed && !recording.trace && !recording.strip) {
    add_row(earlier->second);
    ++reused_;
    return true;
  }
  if (!env) env = std::make_unique<Environment>(scene);
  EpisodeObserver observer(recording, EpisodeTrace{episode_index, target + " #" + std::to_string(repeat), {}, {}, {}, {}},
                           agent_, *env);
  const EpisodeStats stats =
      run_headless_episode(*env, agent_, seed, scene.episode.max_steps, std::ref(observer));
  observer.close();
  if (stats.interrupted) return false;
  add_row(episode_row(target, repeat, seed, stats, observer.actions()));
  if (recording.trace) result_.traces.push_back(std::move(observer.trace()));
  for (cv::Mat& frame : observer.strip(kStripFrames)) result_.frame_strip.push_back(frame);
  if (!o_.quiet) {
    char extra[96];
    const Aggregate so_far = aggregate(result_.rows);
    std::snprintf(extra, sizeof extra, "AEL %.1f AER %.1f", so_far.ael, so_far.aer);
    progress_->update(static_cast<long>(result_.rows.size()), extra);
  }
  return true;
}

void ProtocolRun::add_row(const EpisodeRow& row) {
  results_->write_row(results_cells(row));
  result_.rows.push_back(row);
}

}  // namespace

EvalResult run_evaluation(EvalOptions o, Agent& agent) {
  o = resolved_options(o);
  if (o.repeats < 1) throw InputError("command line", "--repeats", "must be at least 1");
  const SceneSpec base = protocol_scene(o);
  const std::vector<std::string> targets = evaluation_targets(o);
  // A model that does not fit the scene is refused before any work (agents/agent_fit.h).
  EvalResult result;
  result.allowed_mismatches = check_agent_fits(agent, base, o.allow_mismatch);
  result.options = o;
  result.agent_name = agent.name();
  result.perturbations = describe_perturbations(base);
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (int repeat = 0; repeat < o.repeats; ++repeat) result.planned_episodes += o.shard.owns(episode_unit(o, t, repeat));
  const std::filesystem::path out(o.out);
  create_output_folder(out);
  install_interrupt_handler();
  ProtocolRun(o, agent, result).run(base, targets);
  // The files made from the whole run.
  write_traces_csv(result.traces, out / "traces.csv");
  write_eval_summary(result, out / "summary.json");
  write_eval_plots(result, out);
  write_eval_report(result, out / "report.md");
  return result;
}

}  // namespace avt
