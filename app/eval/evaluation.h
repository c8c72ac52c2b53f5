#pragma once
// The one-shot evaluation protocol (paper §II-C): N targets x R repeats with fixed seeds,
// one agent, one actuator mode, one perturbation set.
#include <cstdint>
#include <Eigen/Core>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "app/eval/metrics.h"
#include "app/eval/shard.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct EvalOptions {
  std::string agent = "random";                     // agent spec
  std::string actuator = "force";                   // force | velocity | position
  std::string split = "eval";                       // eval | train | all
  std::string targets;                              // comma list of names, overrides split
  int repeats = 20;                                 // R
  std::string perturb = "none";                     // none | noise | delay | blur1..4 | list
  std::uint64_t seed = 0;                           // base of the fixed episode seeds
  std::string out = "out/eval";                     // output folder
  std::string scene = "scenes/experiments/base.json";  // base scene: chaser, camera, episode
  int max_steps = 0;                                // 0: the scene's max_steps
  int video_every = 0;                              // record every K-th episode (0: none)
  int plot_episodes = 3;                            // episodes traced for the plots
  bool quick = false;                               // 2 repeats, 300 steps: plumbing check
  bool quiet = false;                               // no progress line
  bool resume = false;                              // keep the finished episodes a killed run left in out
  ShardSpec shard;                                  // run only this shard's episodes (default 1/1: all)
  long unit_offset = 0;                             // unit number of episode (0, 0) in the shard deal
  bool allow_mismatch = false;                      // run an agent built for another scene (logged)
};

// Per-step trace of an episode, for the tracking-error and trajectory plots.
struct EpisodeTrace {
  int episode = 0;                   // protocol index: target index x repeats + repeat
  std::string label;                 // "target #repeat"
  std::vector<double> time_s;        // s
  std::vector<double> error_m;       // m, e
  std::vector<Eigen::Vector3d> chaser_I;  // m, chaser position in I
  std::vector<Eigen::Vector3d> target_I;  // m, target position in I
};

struct EvalResult {
  EvalOptions options;
  std::string agent_name;            // the agent's own label (oracle says "upper bound")
  std::string perturbations;         // canonical perturbation text
  std::vector<EpisodeRow> rows;      // finished episodes only
  std::vector<EpisodeTrace> traces;  // the first plot_episodes episodes
  std::vector<cv::Mat> frame_strip;  // RGB frames of episode 0 with the tracker box drawn
  int planned_episodes = 0;
  bool interrupted = false;
  double wall_s = 0;                 // s
  std::vector<std::string> allowed_mismatches;  // agent/scene differences run under --allow-mismatch
};

// The options as run_evaluation applies them: --quick caps the repeats and the step limit.
EvalOptions resolved_options(EvalOptions options);

// The targets the options name, in protocol order. Throws InputError on an unknown one.
std::vector<std::string> evaluation_targets(const EvalOptions& options);

// Episode (target index, repeat) is work unit unit_offset + target index x repeats + repeat.
long episode_unit(const EvalOptions& options, std::size_t target_index, int repeat);

// Digest of everything that decides the episodes' outcomes (agent and its model file,
// actuator, targets, repeats, perturbations, seed, scene file, step limit), not where they go.
std::string evaluation_fingerprint(const EvalOptions& options);

// The finished rows of a results.csv written by run_evaluation. Throws InputError naming the
// file and line when it is not one.
std::vector<EpisodeRow> read_results_csv(const std::filesystem::path& path);

// results.csv: one line per finished episode, in the order given.
void write_results_csv(const std::vector<EpisodeRow>& rows, const std::filesystem::path& path);

// The per-step traces of the plotted episodes, as traces.csv holds them.
void write_traces_csv(const std::vector<EpisodeTrace>& traces, const std::filesystem::path& path);
std::vector<EpisodeTrace> read_traces_csv(const std::filesystem::path& path);

// Runs the protocol (the episodes options.shard owns) and writes results.csv (row by row),
// traces.csv, summary.json, report.md, plots and videos into options.out. With resume, the
// episodes an earlier run of the same options finished there are kept, not rerun. Throws
// InputError on bad options.
EvalResult run_evaluation(EvalOptions options);
// The same protocol with an agent built by the caller (e.g. a Python policy); options.agent
// is then only its label in the files.
EvalResult run_evaluation(EvalOptions options, Agent& agent);

}  // namespace avt
