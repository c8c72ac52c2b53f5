#include "app/study/motion_study.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/common/episode_runner.h"
#include "app/common/library_scene.h"
#include "app/report/gnuplot.h"
#include "app/study/held_chaser_agent.h"
#include "app/train/training_scene.h"
#include "engine/env/environment.h"
#include "engine/env/initial_state.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/enum_names.h"

namespace avt {

namespace {

constexpr int kQuickTargets = 2;
constexpr int kQuickPatternSteps = 20;

// The scene of one cell: the target at r* (fixed attitude, no spin) moving in `pattern`.
// `model` empty: the base scene's own first target (a library model or a user mesh).
SceneSpec pattern_scene(const SceneSpec& base, const std::string& model, MotionPreset pattern, double speed) {
  SceneSpec scene = base;
  if (model.empty())
    scene.targets.resize(1);
  else
    scene = scene_with_model(base, model);
  TargetSpec& target = scene.targets[0];
  target.motion = pattern;
  target.motion_speed_mps = speed;
  target.initial.random = false;
  target.initial.p_C_T_m = base.episode.r_star_m;
  target.initial.w_T_degps.setZero();
  return scene;
}

void write_csvs(const MotionStudyResult& r, const std::filesystem::path& out) {
  CsvWriter actions(out / "motion_actions.csv", {"agent", "target", "pattern", "action", "count"});
  CsvWriter agreement(out / "motion_agreement.csv", {"agent", "target", "pattern", "steps", "agreement", "chance"});
  for (const MotionCell& c : r.cells) {
    for (int a = 0; a < kActionCount; ++a)
      actions.write_row({r.agent_name, c.target, to_string(c.pattern), std::to_string(a), std::to_string(c.counts[a])});
    agreement.write_row({r.agent_name, c.target, to_string(c.pattern), std::to_string(c.steps), csv_number(c.agreement),
                         csv_number(c.chance)});
  }
}

// Fig. 16: one panel per pattern, clustered bars of action counts per target.
void plot_actions(const MotionStudyResult& r, const std::filesystem::path& png) {
  const std::vector<std::string>& targets = r.targets;
  std::string commands = "set multiplot layout 2,3 title \"Chosen actions with the chaser held still: " +
                         r.agent_name + "\" noenhanced\nset style data histograms\nset style histogram clustered gap 1\n"
                         "set style fill solid 0.8 noborder\nset grid ytics\nset xlabel 'action'\nset ylabel 'count'\n"
                         "set key top right font ',7' noenhanced\nset yrange [0:*]\n";
  for (MotionPreset pattern : r.patterns) {
    std::ostringstream rows;
    rows << "action";
    for (const std::string& t : targets) rows << ' ' << t;
    rows << '\n';
    for (int a = 0; a < kActionCount; ++a) {
      rows << a;
      for (const std::string& t : targets)
        for (const MotionCell& c : r.cells)
          if (c.target == t && c.pattern == pattern) rows << ' ' << c.counts[a];
      rows << '\n';
    }
    const std::string name = std::string("p") + to_string(pattern);
    commands += gnuplot_datablock(name, rows.str()) + "set title '" + to_string(pattern) + "'\nplot for [i=2:" +
                std::to_string(targets.size() + 1) + "] $" + name + " using i:xtic(1) title columnhead\n";
  }
  render_gnuplot_png(commands + "unset multiplot\n", png, 1200, 700);
}

// Share of one pattern's decisions (over all targets) that agree, or (chance) that a uniform
// choice would have agreed on.
double pattern_agreement(const MotionStudyResult& r, MotionPreset pattern, double MotionCell::*share = &MotionCell::agreement) {
  double agree = 0;
  int steps = 0;
  for (const MotionCell& c : r.cells)
    if (c.pattern == pattern) agree += c.*share * c.steps, steps += c.steps;
  return steps > 0 ? agree / steps : 0;
}

void plot_agreement(const MotionStudyResult& r, const std::filesystem::path& png) {
  std::ostringstream rows;
  for (MotionPreset pattern : r.patterns)
    rows << to_string(pattern) << ' ' << pattern_agreement(r, pattern) << ' '
         << pattern_agreement(r, pattern, &MotionCell::chance) << '\n';
  render_gnuplot_png(gnuplot_datablock("a", rows.str()) + "set title \"Agreement with the target's motion: " +
                         r.agent_name + "\" noenhanced\nset yrange [0:1]\nset ylabel 'share of decisions that agree'\n"
                         "set style fill solid 0.7\nset boxwidth 0.6\nset grid ytics\n"
                         "plot $a using 0:2:xtic(1) with boxes title 'agent', $a using 0:3 with points pt 7 ps 1.5 "
                         "lc rgb 'black' title 'chance (uniform choice)'\n",
                     png);
}

}  // namespace

const std::array<MotionPreset, 6>& motion_patterns() {
  static const std::array<MotionPreset, 6> patterns = {MotionPreset::Left, MotionPreset::Right,   MotionPreset::Up,
                                                       MotionPreset::Down, MotionPreset::Forward, MotionPreset::Backward};
  return patterns;
}

bool action_agrees(int action, MotionPreset pattern) {
  return action_directions()[action].dot(motion_direction_C(pattern)) > 0;
}

bool decision_agrees(int action, MotionPreset pattern, double error_m, double hold_radius_m) {
  return action == 0 ? error_m <= hold_radius_m : action_agrees(action, pattern);
}

nlohmann::json motion_summary_json(const MotionStudyResult& r, const MotionStudyOptions& o) {
  nlohmann::json per_pattern = nlohmann::json::object(), chance = nlohmann::json::object();
  for (MotionPreset pattern : r.patterns) {
    per_pattern[to_string(pattern)] = pattern_agreement(r, pattern);
    chance[to_string(pattern)] = pattern_agreement(r, pattern, &MotionCell::chance);
  }
  return {{"agent", o.agent},   {"agent_name", r.agent_name}, {"actuator", o.actuator},
          {"targets", r.targets}, {"steps", r.steps},           {"speed_mps", o.speed_mps},
          {"agreement", r.agreement}, {"agreement_per_pattern", per_pattern},
          {"chance", r.chance},       {"chance_per_pattern", chance},
          {"hold_rule", "action 0 agrees while e <= the position step"}};
}

std::vector<std::string> motion_study_targets(const MotionStudyOptions& o, const SceneSpec& base) {
  if (o.targets != "scene") return target_models(o.targets);
  if (base.targets.empty()) throw InputError("command line", "--targets", "the scene has no target");
  return {target_name(base.targets[0])};
}

MotionStudyResult compute_motion_study(MotionStudyOptions o, SceneSpec base, const StudyProgress& progress) {
  if (o.quick) o.steps = std::min(o.steps, kQuickPatternSteps);
  base.chaser.actuator = parse_actuator(o.actuator, "command line", "--actuator");
  std::vector<std::string> targets = motion_study_targets(o, base);
  if (o.quick && targets.size() > kQuickTargets) targets.resize(kQuickTargets);
  std::unique_ptr<Agent> agent = make_agent(o.agent);
  check_agent_fits(*agent, base, o.allow_mismatch);  // before any work (agents/agent_fit.h)
  HeldChaserAgent held(*agent);
  if (agent->spec_mismatch_accepted()) held.accept_spec_mismatch();  // the wrapper meets the scene too
  o.steps = std::min(o.steps, base.episode.max_steps);

  // One episode per (target, pattern); every decision is counted.
  MotionStudyResult result;
  result.agent_name = agent->name();
  result.targets = targets;
  result.patterns = o.patterns.empty() ? std::vector<MotionPreset>(motion_patterns().begin(), motion_patterns().end())
                                       : o.patterns;
  const double hold_radius_m = base.chaser.position_step_m;  // within one action step of r*
  const int episodes = static_cast<int>(targets.size() * result.patterns.size());
  double agree_total = 0, chance_total = 0;
  int steps_total = 0;
  for (const std::string& target : targets)
    for (MotionPreset pattern : result.patterns) {
      Environment env(pattern_scene(base, o.targets == "scene" ? "" : target, pattern, o.speed_mps));
      // e at each decision: the state after reset, then after every step.
      std::vector<double> error_m;
      run_headless_episode(env, held, o.seed, o.steps,
                  [&](const StepResult& r, const ChaserCommand*) { error_m.push_back(r.info.error_m); });
      MotionCell cell{target, pattern, {}, static_cast<int>(held.chosen().size()), 0, 0};
      double agree = 0, chance = 0;
      for (std::size_t k = 0; k < held.chosen().size(); ++k) {
        const int action = held.chosen()[k];
        ++cell.counts[action];
        agree += decision_agrees(action, pattern, error_m[k], hold_radius_m) ? 1 : 0;
        int agreeing = 0;
        for (int a = 0; a < kActionCount; ++a) agreeing += decision_agrees(a, pattern, error_m[k], hold_radius_m);
        chance += static_cast<double>(agreeing) / kActionCount;
      }
      cell.agreement = cell.steps > 0 ? agree / cell.steps : 0;
      cell.chance = cell.steps > 0 ? chance / cell.steps : 0;
      agree_total += agree;
      chance_total += chance;
      steps_total += cell.steps;
      result.cells.push_back(cell);
      report_progress(progress, static_cast<int>(result.cells.size()), episodes);
    }
  result.agreement = steps_total > 0 ? agree_total / steps_total : 0;
  result.chance = steps_total > 0 ? chance_total / steps_total : 0;
  result.steps = o.steps;
  return result;
}

void write_motion_study(const MotionStudyResult& result, const MotionStudyOptions& o, const std::filesystem::path& out) {
  // Files: the counts, the agreement, a summary and the two figures.
  create_output_folder(out);
  write_csvs(result, out);
  write_file_atomically(out / "summary.json", motion_summary_json(result, o).dump(2) + "\n");
  plot_actions(result, out / "actions_by_pattern.png");
  plot_agreement(result, out / "agreement.png");
}

MotionStudyResult run_motion_study(MotionStudyOptions o, const StudyProgress& progress) {
  const MotionStudyResult result = compute_motion_study(o, load_scene(o.scene), progress);
  write_motion_study(result, o, o.out);
  return result;
}

}  // namespace avt
