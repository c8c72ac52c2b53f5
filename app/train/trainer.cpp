#include "app/train/trainer.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/model_requirements.h"
#include "agents/dqn/replay_buffer.h"
#include "agents/dqn/torch_module.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "app/common/episode_runner.h"
#include "app/train/epsilon_greedy_agent.h"
#include "app/train/experience_recorder.h"
#include "app/train/validation_eval.h"
#include "app/train/training_log.h"
#include "app/train/training_scene.h"
#include "engine/env/environment.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kCheckpointFile = "checkpoint.avtdqn";

// Training and warm-up episodes use their own protocol streams, apart from avt eval's.
std::uint64_t training_seed(std::uint64_t base, std::uint64_t offset, long index) {
  return protocol_seed(base, offset, static_cast<std::uint64_t>(index));
}

// Linear from epsilon_start at episode 0 to epsilon_end after the decay, then flat.
double epsilon_at(const TrainOptions& o, int episode) {
  const int decay = o.epsilon_decay_episodes > 0 ? o.epsilon_decay_episodes : std::max(1, o.episodes / 2);
  const double progress = std::min(1.0, static_cast<double>(episode) / decay);
  return o.epsilon_start + (o.epsilon_end - o.epsilon_start) * progress;
}

NetworkSpec network_spec(const TrainOptions& o, const SceneSpec& scene) {
  NetworkSpec spec;
  spec.net = parse_net_kind(o.net, "--net");
  spec.input = parse_input(o.input, "--input");
  spec.history = o.history;
  spec.resolution_px = o.resolution > 0 ? o.resolution : default_resolution_px(spec.net);
  spec.depth_far_m = scene.camera.far_m;
  spec.dueling = o.dueling;
  if (spec.dueling && spec.net != QNetKind::ConvNet)
    throw InputError("command line", "--dueling", "applies to --net convnet only (got " + o.net + ")");
  return spec;
}

LearnerConfig learner_config(const TrainOptions& o) {
  if (o.loss != "huber" && o.loss != "mse")
    throw InputError("command line", "--loss", "must be huber or mse (got \"" + o.loss + "\")");
  LearnerConfig config;
  config.gamma = o.gamma;
  config.learning_rate = o.learning_rate;
  config.huber_loss = o.loss == "huber";
  config.double_dqn = o.double_dqn;
  config.augment_shift_px = o.augment_shift_px;
  return config;
}

std::string episode_folder(int episode) {
  char name[16];
  std::snprintf(name, sizeof name, "ep%04d", episode);
  return name;
}

// The library model a scene tracks, or the scene's name for a mesh file.
std::string target_label(const SceneSpec& scene) {
  return scene.targets[0].model.empty() ? scene.name : scene.targets[0].model;
}

// What a training checkpoint restores besides the networks and Adam.
struct Counters {
  int episode = 0;       // training episodes finished
  long env_steps = 0;    // warm-up included
  long updates = 0;      // Adam steps
  double wall_s = 0;     // s spent by the earlier parts of the run
  nlohmann::json best = nullptr;  // the best validation so far: {episode, ael, aer, wall_s}
};

// Prioritized replay's importance exponent: linear from --per-beta at episode 0 to 1 at the end.
double per_beta_at(const TrainOptions& o, int episode) {
  return o.per_beta + (1.0 - o.per_beta) * std::min(1.0, static_cast<double>(episode) / std::max(1, o.episodes));
}

}  // namespace

TrainResult train_dqn(const TrainOptions& o) {
  // Everything that can be a user's mistake is checked before any work.
  const std::vector<SceneSpec> scenes = training_scenes(o);
  const NetworkSpec spec = network_spec(o, scenes.front());
  // Every model file says which scene it fits (the training scenes share chaser and camera).
  const nlohmann::json trained_for = to_json(requirements_of(scenes.front()));
  const LearnerConfig config = learner_config(o);
  if (o.eval_every > 0) validation_targets(o.validate);  // a held-out target here is an error
  if (o.replay_capacity < o.batch + 2 * spec.history)
    throw InputError("command line", "--replay", "must hold at least batch + 2 x history frames");
  torch_module().configure_threads(o.threads);
  const std::filesystem::path out(o.out);
  const std::filesystem::path checkpoint = out / kCheckpointFile;
  const std::filesystem::path model = out / kFinalModelFile;
  if (o.resume && !std::filesystem::exists(checkpoint))
    throw InputError(checkpoint.string(), "--resume", "no checkpoint to resume from");

  // The learner, fresh or restored with its counters and exploration stream.
  DqnLearner learner(spec, config, o.seed);
  std::mt19937_64 rng(o.seed ^ 0x5DEECE66DULL);
  Counters restored;
  if (o.resume) {
    const nlohmann::json state = learner.load_checkpoint(checkpoint);
    restored = {state.at("episode").get<int>(), state.at("env_steps").get<long>(), state.at("updates").get<long>(),
                state.at("wall_s").get<double>(), state.value("best_validation", nlohmann::json())};
    std::istringstream(state.at("rng").get<std::string>()) >> rng;
  }
  create_output_folder(out / "models");
  const std::string command = train_command_line(o);
  write_file_atomically(out / "command.txt", command + (o.resume ? " --resume" : "") + "\n");
  install_interrupt_handler();

  // Replay, acting history, the learning agent and the recorder that ties them together.
  ReplayBuffer replay(spec, static_cast<std::size_t>(o.replay_capacity),
                      ReplayOptions{o.n_step, o.gamma, o.prioritized, o.per_alpha});
  FrameHistory history(spec);
  EpsilonGreedyAgent agent(learner, history, rng);
  ExperienceRecorder recorder(learner, history, replay, rng, o.update_every, o.batch);
  recorder.restore_counts(restored.env_steps, restored.updates);
  const auto observe = [&](const StepResult& r, const ChaserCommand* c) { recorder.observe(r, c); };
  std::vector<std::unique_ptr<Environment>> envs(scenes.size());
  const auto env_for = [&](long index) -> Environment& {
    auto& env = envs[static_cast<std::size_t>(index) % envs.size()];
    if (!env) env = std::make_unique<Environment>(scenes[static_cast<std::size_t>(index) % scenes.size()]);
    return *env;
  };
  TrainingLog log(out, restored.episode);
  const std::string title = o.net + " " + o.input + ", " + o.reward + " reward, targets " + o.targets;
  const auto t0 = Clock::now();
  const auto wall_s = [&] { return restored.wall_s + std::chrono::duration<double>(Clock::now() - t0).count(); };
  if (!o.quiet)
    std::fprintf(stderr, "train %s %s: %zu targets, replay %d frames = %.0f MB, input %dx%dx%d, %d threads%s\n",
                 o.net.c_str(), o.input.c_str(), scenes.size(), o.replay_capacity, replay.memory_bytes() / 1e6,
                 spec.input_channels(), spec.resolution_px, spec.resolution_px, torch_module().threads(),
                 o.resume ? (", resuming at episode " + std::to_string(restored.episode)).c_str() : "");

  // Warm-up: fill the replay before learning (uniform actions; on resume the restored policy
  // at its restored epsilon, since the replay itself is not saved).
  agent.set_epsilon(o.resume ? epsilon_at(o, restored.episode) : 1.0);
  for (long w = 0; static_cast<int>(replay.size()) < o.initial_experiences && !interrupted(); ++w)
    run_headless_episode(env_for(w), agent, training_seed(o.seed, kWarmupSeedOffset, w + restored.episode * 1000L),
                o.max_steps, observe);
  recorder.set_learning(true);

  // Training episodes: cycle the targets, decay epsilon, sync the target network, checkpoint.
  ProgressLine progress("train " + o.net + " " + o.input, o.episodes - restored.episode, "episodes");
  double agent_s = 0, env_s = 0;
  int episode = restored.episode;
  std::string last_eval = "-";
  nlohmann::json best = restored.best;
  const auto save_checkpoint = [&] {
    learner.save_checkpoint(checkpoint, {{"episode", episode}, {"env_steps", recorder.env_steps()},
                                         {"updates", recorder.updates()}, {"wall_s", wall_s()},
                                         {"rng", (std::ostringstream() << rng).str()}, {"command", command},
                                         {"best_validation", best}});
    learner.save_model(model, {{"episodes", episode}, {"command", command}}, trained_for);
    write_training_curves(log.curves(title), out / "curves.png");
  };
  // A wall-clock budget ends the run early, as a finished one: its last model is validated.
  const auto over_budget = [&] { return o.wall_budget_min > 0 && wall_s() >= 60.0 * o.wall_budget_min; };
  bool stopped_by_budget = false;
  while (episode < o.episodes && !interrupted() && !stopped_by_budget) {
    const double epsilon = epsilon_at(o, episode);
    agent.set_epsilon(epsilon);
    recorder.set_per_beta(per_beta_at(o, episode));
    const EpisodeStats stats =
        run_headless_episode(env_for(episode), agent, training_seed(o.seed, kTrainingSeedOffset, episode), o.max_steps, observe);
    if (stats.interrupted) break;
    agent_s += stats.agent_seconds;
    env_s += stats.env_seconds;
    log.write_episode({episode, target_label(scenes[episode % scenes.size()]), stats.length, stats.episode_return,
                       agent.mean_max_q(), recorder.take_mean_loss(), epsilon, recorder.env_steps(), recorder.updates(),
                       wall_s()});
    ++episode;
    if (episode % o.target_update_episodes == 0) learner.sync_target();
    // Validation of the greedy policy (files under eval/epNNNN); the best one is the selected model.
    if (o.eval_every > 0 && (episode % o.eval_every == 0 || episode == o.episodes || over_budget())) {
      const std::filesystem::path snapshot = out / "models" / (episode_folder(episode) + ".avtdqn");
      learner.save_model(snapshot, {{"episodes", episode}, {"command", command}}, trained_for);
      const Aggregate validation = evaluate_validation(o, snapshot, out / "eval" / episode_folder(episode));
      if (interrupted()) break;
      log.write_eval(episode, validation, wall_s());
      if (best.is_null() || better_validation(validation, Aggregate{0, best.at("ael"), best.at("aer")})) {
        best = {{"episode", episode}, {"ael", validation.ael}, {"aer", validation.aer}, {"wall_s", wall_s()}};
        copy_file_atomically(snapshot, out / kSelectedModelFile);
        write_file_atomically(out / "selection.json",
                              nlohmann::json{{"selected", best},
                                             {"rule", "highest validation AEL, then AER, on training targets with "
                                                      "seeds disjoint from every evaluation protocol"},
                                             {"validate", o.validate},
                                             {"validation_seed_base", kValidationSeedBase + o.seed}}
                                      .dump(2) + "\n");
      }
      char text[64];
      std::snprintf(text, sizeof text, "%.0f/%.0f", validation.ael, validation.aer);
      last_eval = text;
    }
    if (episode % o.checkpoint_every == 0 || episode == o.episodes || over_budget()) save_checkpoint();
    if (!o.quiet) {
      char extra[160];
      std::snprintf(extra, sizeof extra, "len %d ret %.0f eps %.2f Q %.1f steps %ld | validation AEL/AER %s",
                    stats.length, stats.episode_return, epsilon, agent.mean_max_q(), recorder.env_steps(),
                    last_eval.c_str());
      progress.update(episode - restored.episode, extra);
    }
    stopped_by_budget = over_budget();
  }
  progress.finish();

  // An interrupted run keeps what it finished: checkpoint at the last whole episode.
  TrainResult result;
  result.interrupted = interrupted();
  if (result.interrupted && episode > restored.episode) save_checkpoint();
  log.close();
  result.episodes_done = episode;
  result.env_steps = recorder.env_steps();
  result.updates = recorder.updates();
  result.wall_s = wall_s();
  result.replay_bytes = replay.memory_bytes();
  result.model = model;
  // The held-out protocol, once, on the model chosen by validation alone.
  nlohmann::json held_out = nullptr;
  if (o.test_selected && !result.interrupted && std::filesystem::exists(out / kSelectedModelFile)) {
    const Aggregate test = evaluate_held_out_once(o, out / kSelectedModelFile, out / "heldout");
    held_out = {{"model", (out / kSelectedModelFile).string()}, {"ael", test.ael}, {"aer", test.aer},
                {"episodes", test.episodes}, {"report", (out / "heldout" / "report.md").string()}};
  }
  const double run_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const nlohmann::json summary = {
      {"command", command},
      {"network", to_json(spec)},
      {"episodes_done", result.episodes_done},
      {"env_steps", result.env_steps},
      {"updates", result.updates},
      {"wall_s", result.wall_s},
      {"interrupted", result.interrupted},
      {"torch_threads", torch_module().threads()},
      {"selected_by_validation", best},
      {"stopped_by_wall_budget", stopped_by_budget},
      {"held_out_test", held_out},
      {"replay", {{"capacity_frames", o.replay_capacity}, {"frame_bytes", spec.frame_bytes()},
                  {"memory_bytes", result.replay_bytes}}},
      // This part's wall time split: act (forward + epsilon), env.step, and the rest (encode,
      // replay, Adam steps, warm-up, logs, evaluations).
      {"this_run_s", {{"total", run_s}, {"act", agent_s}, {"env", env_s}, {"learn_and_other", run_s - agent_s - env_s}}},
  };
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace avt
