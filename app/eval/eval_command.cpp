#include "app/eval/eval_command.h"

#include <chrono>
#include <cstdio>

#include "agents/registry.h"
#include "app/common/interrupt.h"
#include "app/eval/eval_merge.h"
#include "engine/io/input_error.h"
#include "engine/scene/enum_names.h"

namespace avt {

void add_eval_command(CLI::App& app, EvalCommandOptions& command) {
  EvalOptions& o = command.eval;
  CLI::App* eval = app.add_subcommand(
      "eval", "One-shot evaluation: N targets x R repeats -> results.csv, summary.json, report.md, plots");
  eval->add_option("--agent", o.agent, "Agent spec: " + agent_specs_help())->capture_default_str();
  eval->add_option("--actuator", o.actuator, "Actuator mode")
      ->check(CLI::IsMember(names_of(actuator_names())))
      ->capture_default_str();
  eval->add_option("--split", o.split, "Targets: eval (6 held out), train (12) or all (18)")
      ->check(CLI::IsMember({"eval", "train", "all"}))
      ->capture_default_str();
  eval->add_option("--targets", o.targets, "Comma-separated library models (overrides --split)");
  eval->add_option("--repeats", o.repeats, "Repeats R per target")->check(CLI::Range(1, 100000))->capture_default_str();
  eval->add_option("--perturb", o.perturb, "none, noise, delay, blur1..blur4, or a comma list")->capture_default_str();
  eval->add_option("--seed", o.seed, "Base seed of the fixed episode seeds")->check(CLI::NonNegativeNumber)->capture_default_str();
  eval->add_option("--out", o.out, "Output folder")->capture_default_str();
  eval->add_option("--scene", o.scene, "Base scene (chaser, camera, episode rules)")->capture_default_str();
  eval->add_option("--max-steps", o.max_steps, "Episode step limit (0: the scene's)")->check(CLI::Range(0, 1000000));
  eval->add_option("--video-every", o.video_every, "Record every K-th episode to videos/ (0: none)")
      ->check(CLI::Range(0, 1000000));
  eval->add_option("--plot-episodes", o.plot_episodes, "Episodes traced in the plots")->check(CLI::Range(1, 20))
      ->capture_default_str();
  eval->add_flag("--quick", o.quick, "2 repeats and 300-step episodes: checks the plumbing in minutes");
  eval->add_flag("--allow-mismatch", o.allow_mismatch,
                 "Run an agent built for another actuator or camera than the scene's (logged in summary.json)");
  eval->add_flag("--resume", o.resume, "Keep the episodes an interrupted run of the same options left in --out");
  eval->add_option("--shard", command.shard, "Run only shard K of N (\"K/N\") into OUT/shards/K-of-N");
  eval->add_flag("--merge", command.merge, "Merge OUT/shards/*-of-N (same options) into OUT instead of running");
}

int eval_command(const EvalCommandOptions& command) {
  EvalOptions o = command.eval;
  if (command.merge && !command.shard.empty())
    throw InputError("command line", "--merge", "merges every shard: give it without --shard");
  if (command.merge) {
    const nlohmann::json s = merge_evaluation(o, complete_shard_set(o.out), evaluation_fingerprint(o));
    std::printf("merged %zu shards: %d episodes, AEL %.2f, AER %.2f -> %s\n", s.at("shards").size(),
                s.at("overall").at("episodes").get<int>(), s.at("overall").at("ael").get<double>(),
                s.at("overall").at("aer").get<double>(), o.out.c_str());
    return 0;
  }
  std::optional<ShardSpec> shard;
  if (!command.shard.empty()) {
    shard = parse_shard(command.shard);
    o.shard = *shard;
    o.out = shard_folder(o.out, *shard).string();
    o.resume = true;  // a requeued shard continues where it stopped
  }
  const EvalResult r = run_evaluation(o);
  if (shard && !r.interrupted)
    write_shard_marker(o.out, {evaluation_fingerprint(o), shard->label(), r.planned_episodes, r.wall_s});
  const Aggregate all = aggregate(r.rows);
  std::printf("%s %s %s: %d episodes, AEL %.2f, AER %.2f, %.0f decisions/s, %.0f env steps/s -> %s\n",
              r.agent_name.c_str(), o.actuator.c_str(), r.perturbations.c_str(), all.episodes, all.ael, all.aer,
              all.decisions_per_s, all.env_steps_per_s, o.out.c_str());
  return r.interrupted ? kExitInterrupted : 0;
}

}  // namespace avt
