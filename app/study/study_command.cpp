#include "app/study/study_command.h"

#include <cstdio>

#include "agents/registry.h"
#include "engine/scene/enum_names.h"

namespace avt {

void add_study_command(CLI::App& app, StudyOptions& o) {
  CLI::App* study = app.add_subcommand("study", "What an agent learnt: Q heatmaps (qmap) or motion-pattern actions (motion); PBVS gains (gains)");
  study->require_subcommand(1);

  CLI::App* qmap = study->add_subcommand("qmap", "Q heatmaps: actions x time for recorded episodes, and over target offsets");
  qmap->add_option("--agent", o.qmap.agent, "An agent reporting Q-values: dqn:PATH")->required();
  qmap->add_option("--targets", o.qmap.targets, "eval, train, all, single:NAME or NAME,NAME")->capture_default_str();
  qmap->add_option("--scene", o.qmap.scene, "Base scene")->capture_default_str();
  qmap->add_option("--out", o.qmap.out, "Output folder")->capture_default_str();
  qmap->add_option("--steps", o.qmap.steps, "Steps per recorded episode")->check(CLI::Range(1, 100000))->capture_default_str();
  qmap->add_option("--half-width", o.qmap.half_width_m, "Offsets span +-this in x and y (m)")->check(CLI::Range(0.0, 10.0))
      ->capture_default_str();
  qmap->add_option("--grid-step", o.qmap.grid_step_m, "Grid spacing (m)")->capture_default_str();
  qmap->add_option("--depths", o.qmap.depths_m, "Target z for each map (m)")->check(CLI::Range(0.5, 19.0));
  qmap->add_option("--seed", o.qmap.seed, "Episode seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  qmap->add_flag("--quick", o.qmap.quick, "One target, 60 steps, a 1 m grid at z 3, 5, 7");
  qmap->add_flag("--allow-mismatch", o.qmap.allow_mismatch, "Run an agent built for another actuator or camera than the scene's (warned on stderr)");

  CLI::App* motion = study->add_subcommand("motion", "Paper Fig. 16: actions chosen with the chaser held still");
  motion->add_option("--agent", o.motion.agent, "Agent spec: " + agent_specs_help())->capture_default_str();
  motion->add_option("--targets", o.motion.targets, "eval, train, all, single:NAME or NAME,NAME")->capture_default_str();
  std::vector<std::string> pattern_names;
  for (MotionPreset pattern : motion_patterns()) pattern_names.emplace_back(to_string(pattern));
  motion->add_option("--patterns", o.motion_patterns, "Comma list of patterns (default: all six)")
      ->delimiter(',')->check(CLI::IsMember(pattern_names));
  motion->add_option("--actuator", o.motion.actuator, "Actuator the agent commands")
      ->check(CLI::IsMember(names_of(actuator_names())))->capture_default_str();
  motion->add_option("--scene", o.motion.scene, "Base scene")->capture_default_str();
  motion->add_option("--out", o.motion.out, "Output folder")->capture_default_str();
  motion->add_option("--steps", o.motion.steps, "Steps per pattern")->check(CLI::Range(1, 100000))->capture_default_str();
  motion->add_option("--speed", o.motion.speed_mps, "Target speed (m/s)")->check(CLI::Range(0.0, 10.0))->capture_default_str();
  motion->add_option("--seed", o.motion.seed, "Episode seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  motion->add_flag("--quick", o.motion.quick, "Two targets, 20 steps");
  motion->add_flag("--allow-mismatch", o.motion.allow_mismatch, "Run an agent built for another actuator or camera than the scene's (warned on stderr)");

  CLI::App* gains = study->add_subcommand("gains", "PID gain grid of PBVS on the training targets (agents/pbvs/README.md)");
  gains->add_option("--agent", o.gains.agent, "oracle (control alone) or pbvs:kcf")
      ->check(CLI::IsMember({"oracle", "pbvs:kcf"}))->capture_default_str();
  gains->add_option("--actuator", o.gains.actuator, "Which grid: force (kp x kd) or velocity (kp x ki)")
      ->check(CLI::IsMember({"force", "velocity"}))->capture_default_str();
  gains->add_option("--out", o.gains.out, "Output folder (gains.csv)")->capture_default_str();
  gains->add_option("--seeds", o.gains.seeds_per_target, "Starts per target (0: 24 for oracle, 2 for pbvs:kcf)")
      ->check(CLI::Range(0, 10000))->capture_default_str();
  gains->add_flag("--quick", o.gains.quick, "Two gain sets, one target, one start, 60 steps");
}

int study_command(const CLI::App& app, const StudyOptions& o) {
  const CLI::App* study = app.get_subcommand("study");
  if (study->got_subcommand("qmap")) {
    run_qmap_study(o.qmap);
    std::printf("qmap study of %s -> %s\n", o.qmap.agent.c_str(), o.qmap.out.c_str());
    return 0;
  }
  if (study->got_subcommand("gains")) {
    run_gain_study(o.gains);
    std::printf("gain study of %s (%s) -> %s\n", o.gains.agent.c_str(), o.gains.actuator.c_str(), o.gains.out.c_str());
    return 0;
  }
  MotionStudyOptions motion = o.motion;
  for (const std::string& name : o.motion_patterns)
    for (MotionPreset pattern : motion_patterns())
      if (name == to_string(pattern)) motion.patterns.push_back(pattern);
  const MotionStudyResult r = run_motion_study(motion);
  std::printf("motion study of %s: agreement %.3f over %zu episodes -> %s\n", r.agent_name.c_str(), r.agreement,
              r.cells.size(), o.motion.out.c_str());
  return 0;
}

}  // namespace avt
