#pragma once
// `avt study motion` (paper §V-B-3, Fig. 16): the target starts at r* and translates left,
// right, up, down, forward or backward; the chaser is held still; the agent's chosen actions
// are counted. Agreement is the share of chosen actions whose translation has a positive
// component along the target's motion relative to the chaser (the chaser is still, so that
// is the pattern's own direction in C); holding (action 0) agrees while the target is still
// within one action step (the position step, 0.5 m) of r*, where moving would overshoot.
// Each score comes with its chance level: the agreement a uniform choice among the 11
// actions would get on the same decisions (3/11 for a lateral pattern, 1/11 for forward or
// backward, plus 1/11 while holding counts), so patterns can be compared.
// Writes motion_actions.csv, motion_agreement.csv, summary.json, actions_by_pattern.png and
// agreement.png into the output folder. The studio's Study panel computes and writes with the
// same two functions (compute_motion_study, write_motion_study), so its dump and the CLI give
// the same files for the same inputs.
#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/study/study_progress.h"
#include "engine/env/action_set.h"
#include "engine/scene/scene_spec.h"

namespace avt {

struct MotionStudyOptions {
  std::string agent = "oracle";                        // agent spec (any: dqn:PATH, pbvs:kcf, oracle, ...)
  std::string targets = "eval";                        // eval | train | all | single:NAME | NAME,NAME | scene
  std::vector<MotionPreset> patterns;                  // empty: the six of motion_patterns()
  std::string actuator = "position";                   // actuator the agent commands (held at action 0)
  std::string scene = "scenes/experiments/base.json";  // base scene: chaser, camera, episode rules
  std::string out = "out/study/motion";                // output folder
  int steps = 50;                                      // steps per pattern episode
  double speed_mps = 0.3;                              // m/s, speed of the motion patterns
  std::uint64_t seed = 0;                              // episode seed (agent randomness)
  bool quick = false;                                  // 2 targets, 20 steps: a plumbing check
  bool allow_mismatch = false;                         // run an agent built for another scene (warned)
};

// Counts for one (target, pattern) episode.
struct MotionCell {
  std::string target;                       // library model
  MotionPreset pattern = MotionPreset::Left;
  std::array<int, kActionCount> counts{};   // chosen actions
  int steps = 0;                            // decisions made (the episode may end early if lost)
  double agreement = 0;                     // share of decisions along the motion
  double chance = 0;                        // the same share for a uniform choice of action
};

struct MotionStudyResult {
  std::string agent_name;
  std::vector<std::string> targets;         // in study order
  std::vector<MotionPreset> patterns;       // in study order
  std::vector<MotionCell> cells;            // targets x patterns
  int steps = 0;                            // steps per pattern episode, after the quick and scene limits
  double agreement = 0;                     // share over all decisions
  double chance = 0;                        // a uniform choice's share over the same decisions
};

// The six Fig. 16 patterns, in the paper's order.
const std::array<MotionPreset, 6>& motion_patterns();
// Whether action `action` moves the chaser along `pattern`'s direction.
bool action_agrees(int action, MotionPreset pattern);
// Whether a decision agrees: along the motion, or holding while the target is within
// `hold_radius_m` of r* (its error `error_m` when the decision was made).
bool decision_agrees(int action, MotionPreset pattern, double error_m, double hold_radius_m);

// Library models of --targets, or for "scene" the base scene's first target as it is.
std::vector<std::string> motion_study_targets(const MotionStudyOptions& options, const SceneSpec& base);
// The study over `base` (options.scene is not read): options.actuator replaces the base's,
// the quick limits apply. Throws InputError on a bad agent or target list, StudyCancelled
// when `progress` asks to stop (after each pattern episode).
MotionStudyResult compute_motion_study(MotionStudyOptions options, SceneSpec base, const StudyProgress& progress = {});
// The five files into `out` (created if missing).
void write_motion_study(const MotionStudyResult& result, const MotionStudyOptions& options,
                        const std::filesystem::path& out);
// The CLI: options.scene loaded, computed, written into options.out.
MotionStudyResult run_motion_study(MotionStudyOptions options, const StudyProgress& progress = {});
// What summary.json holds: the options and the agreement overall and per pattern.
nlohmann::json motion_summary_json(const MotionStudyResult& result, const MotionStudyOptions& options);

}  // namespace avt
