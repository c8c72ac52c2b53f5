#include "app/train/rtd3_trainer.h"

#include <array>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/model_requirements.h"
#include "agents/dqn/replay_buffer.h"
#include "agents/rtd3/rtd3_learner.h"
#include "app/common/episode_runner.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "app/train/noisy_actor_agent.h"
#include "app/train/privileged_state.h"
#include "app/train/training_conditions.h"
#include "app/train/training_log.h"
#include "app/train/training_scene.h"
#include "app/train/training_schedule.h"
#include "app/train/validation_eval.h"
#include "app/train/validation_selection.h"
#include "engine/env/environment.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

using Rtd3Clock = std::chrono::steady_clock;
constexpr const char* kRtd3CheckpointFile = "checkpoint.avtrtd3";
constexpr const char* kFinalModel = "model.avtrtd3";
constexpr const char* kSelectedModel = "model_selected.avtrtd3";
constexpr const char* kAgentPrefix = "rtd3:";

// Everything that can be a user's mistake, checked before any work.
struct Rtd3Setup {
  std::vector<SceneSpec> scenes;  // cycled one episode each
  ActorSpec spec;
  Rtd3Config config;
  nlohmann::json trained_for;
  ConditionDraw conditions = ConditionDraw::None;
};

Rtd3Setup checked_rtd3_setup(const TrainOptions& o) {
  const auto refuse = [](const std::string& field, const std::string& why) {
    throw InputError("command line", field, why + " (--learner rtd3)");
  };
  if (!o.teacher.empty()) refuse("--teacher", "imitation is a DQN-file learner; the recurrent TD3 learns by reinforcement");
  if (o.prioritized) refuse("--per", "is not implemented for sequence replay");
  if (o.n_step != 1) refuse("--n-step", "must be 1: the window and the next one share all but one frame");
  if (o.input != "rgbd") refuse("--input", "must be rgbd: the actor reads colour and depth");
  if (o.double_dqn || o.dueling) refuse(o.double_dqn ? "--double" : "--dueling", "applies to a DQN only");
  Rtd3Setup setup;
  setup.scenes = training_scenes(o);
  setup.spec.window = o.history;
  setup.spec.resolution_px = o.resolution > 0 ? o.resolution : ActorSpec{}.resolution_px;
  setup.spec.depth_far_m = setup.scenes.front().camera.far_m;
  setup.spec.previous_action = o.previous_action;
  // The command line's own names: --history is range-checked by CLI11, the side here.
  if (!is_actor_resolution(setup.spec.resolution_px)) refuse("--resolution", kActorResolutionRule);
  if (setup.scenes.front().chaser.attitude != AttitudeMode::Fixed)
    refuse("--scene", "the chaser's attitude must be fixed: the actor outputs a translation only");
  setup.config.gamma = o.gamma;
  setup.config.critic_learning_rate = o.learning_rate;
  setup.config.actor_learning_rate = o.learning_rate / 3;
  setup.config.critic_state_size = kPrivilegedStateSize;
  setup.trained_for = to_json(requirements_of(setup.scenes.front()));
  setup.conditions = parse_condition_draw(o.randomise);
  if (o.eval_every > 0) validation_targets(o.validate);
  if (o.replay_capacity < o.batch + 2 * o.history)
    throw InputError("command line", "--replay", "must hold at least batch + 2 x history frames");
  torch_module().configure_threads(o.threads);
  if (o.resume && !std::filesystem::exists(std::filesystem::path(o.out) / kRtd3CheckpointFile))
    throw InputError((std::filesystem::path(o.out) / kRtd3CheckpointFile).string(), "--resume", "no checkpoint to resume from");
  return setup;
}

// Floats kept with each frame: the privileged state, then the action that led to the frame
// when the actor reads it (rtd3_torch.cpp reads them in this order).
int frame_float_count(const ActorSpec& spec) { return kPrivilegedStateSize + (spec.previous_action ? spec.action_size : 0); }

class Rtd3Run {
 public:
  Rtd3Run(const TrainOptions& o, const Rtd3Setup& setup);
  void warm_up();
  void train();
  TrainResult finish();

 private:
  // The StepObserver: each frame encoded once into the window and the replay with the
  // privileged state, and an update every update_every steps once learning.
  void observe(const StepResult& result, const ChaserCommand* command);
  bool train_episode(ProgressLine& progress);
  void validate();
  void save_checkpoint();
  Environment& env_for(long index, std::uint64_t seed);
  nlohmann::json model_info() const { return {{"episodes", episode_}, {"command", command_}, {"randomise", o_.randomise}}; }
  double wall_s() const { return restored_.wall_s + std::chrono::duration<double>(Rtd3Clock::now() - t0_).count(); }
  bool over_budget() const { return o_.wall_budget_min > 0 && wall_s() >= 60.0 * o_.wall_budget_min; }
  TrainingCounters resumed_counters();

  const TrainOptions& o_;
  const Rtd3Setup& setup_;
  const std::filesystem::path out_;
  Rtd3Learner learner_;
  std::mt19937_64 rng_;
  const TrainingCounters restored_;
  const std::string command_;
  ReplayBuffer replay_;
  FrameEncoder encoder_;
  FrameHistory history_;
  NoisyActorAgent agent_;
  std::vector<std::unique_ptr<Environment>> envs_;
  TrainingLog log_;
  const Rtd3Clock::time_point t0_ = Rtd3Clock::now();
  Frame frame_;
  ReplayBatch batch_;
  const EpisodeSpec* episode_rules_ = nullptr;  // of the scene being flown (r*, patience)
  bool learning_ = false;
  long env_steps_ = 0, updates_ = 0;
  double loss_sum_ = 0, q_sum_ = 0;
  long loss_count_ = 0;
  int episode_ = 0;
  nlohmann::json best_;
  std::string last_eval_ = "-";
  bool stopped_by_budget_ = false;
};

Rtd3Run::Rtd3Run(const TrainOptions& o, const Rtd3Setup& setup)
    : o_(o),
      setup_(setup),
      out_(o.out),
      learner_(setup.spec, setup.config, o.seed),
      rng_(o.seed ^ 0x5DEECE66DULL),
      restored_(resumed_counters()),
      command_(prepared_run_folder(o)),
      replay_(setup.spec.frame_spec(), static_cast<std::size_t>(o.replay_capacity),
              ReplayOptions{1, o.gamma, false, 0.6, 1e-3, frame_float_count(setup.spec), setup.spec.action_size}),
      encoder_(setup.spec.frame_spec()),
      history_(setup.spec.frame_spec()),
      agent_(learner_, history_, rng_),
      envs_(setup.scenes.size()),
      log_(out_, restored_.episode),
      env_steps_(restored_.env_steps),
      updates_(restored_.updates),
      episode_(restored_.episode),
      best_(restored_.best) {
  if (!o.quiet)
    std::fprintf(stderr, "train rtd3 (GRU actor over %d frames, twin privileged critics): %zu targets, replay %d frames = %.0f MB, %d threads%s\n",
                 setup.spec.window, setup.scenes.size(), o.replay_capacity, replay_.memory_bytes() / 1e6,
                 torch_module().threads(),
                 o.resume ? (", resuming at episode " + std::to_string(restored_.episode)).c_str() : "");
}

TrainingCounters Rtd3Run::resumed_counters() {
  if (!o_.resume) return {};
  return restored_counters(learner_.load_checkpoint(std::filesystem::path(o_.out) / kRtd3CheckpointFile), rng_);
}

Environment& Rtd3Run::env_for(long index, std::uint64_t seed) {
  const std::size_t i = static_cast<std::size_t>(index) % envs_.size();
  auto& env = envs_[i];
  if (!env) env = std::make_unique<Environment>(setup_.scenes[i]);
  if (setup_.conditions != ConditionDraw::None)
    env->change_conditions(episode_conditions(setup_.scenes[i], setup_.conditions, seed));
  episode_rules_ = &setup_.scenes[i].episode;
  return *env;
}

void Rtd3Run::observe(const StepResult& result, const ChaserCommand* command) {
  encoder_.encode(result.observation, frame_);
  // The frame's floats: its privileged state, then the action that led to it (none at the start).
  const PrivilegedState state = privileged_state(result.info, *episode_rules_);
  std::array<float, kPrivilegedStateSize + 3> floats{};
  std::copy(state.begin(), state.end(), floats.begin());
  if (!command) {
    history_.reset(frame_);
    replay_.begin_episode(frame_, floats.data());
    return;
  }
  std::copy(agent_.last_action().data(), agent_.last_action().data() + 3, floats.begin() + kPrivilegedStateSize);
  history_.push(frame_);
  replay_.add_step(0, static_cast<float>(result.reward), result.terminated, frame_, agent_.last_action().data(),
                   floats.data());
  ++env_steps_;
  if (!learning_ || env_steps_ % o_.update_every != 0) return;
  replay_.sample(o_.batch, rng_, batch_);
  const Rtd3Stats stats = learner_.update(batch_);
  ++updates_;
  loss_sum_ += stats.critic_loss;
  q_sum_ += stats.mean_q;
  ++loss_count_;
}

void Rtd3Run::warm_up() {
  // The fresh actor (near zero: holding still) with the starting noise, or on resume the
  // restored actor at its restored noise, since the replay itself is not saved.
  agent_.set_noise(epsilon_at(o_, restored_.episode));
  const auto observe = [&](const StepResult& r, const ChaserCommand* c) { this->observe(r, c); };
  for (long w = 0; static_cast<int>(replay_.size()) < o_.initial_experiences && !interrupted(); ++w) {
    const std::uint64_t seed = warmup_seed(o_.seed, w, restored_.episode);
    run_headless_episode(env_for(w, seed), agent_, seed, o_.max_steps, observe);
  }
  learning_ = true;
}

void Rtd3Run::train() {
  ProgressLine progress("train rtd3", o_.episodes - restored_.episode, "episodes");
  while (episode_ < o_.episodes && !interrupted() && !stopped_by_budget_)
    if (!train_episode(progress)) break;
  progress.finish();
}

bool Rtd3Run::train_episode(ProgressLine& progress) {
  const double noise = epsilon_at(o_, episode_);
  agent_.set_noise(noise);
  const auto observe = [&](const StepResult& r, const ChaserCommand* c) { this->observe(r, c); };
  const std::uint64_t seed = episode_seed(o_.seed, episode_);
  const EpisodeStats stats = run_headless_episode(env_for(episode_, seed), agent_, seed, o_.max_steps, observe);
  if (stats.interrupted) return false;
  const double mean_loss = loss_count_ > 0 ? loss_sum_ / loss_count_ : std::nan("");
  const double mean_q = loss_count_ > 0 ? q_sum_ / loss_count_ : 0;
  loss_sum_ = q_sum_ = 0;
  loss_count_ = 0;
  // log.csv's columns: mean_max_q holds the critics' mean Q of replayed actions, loss the
  // critics' TD loss, epsilon the noise std.
  log_.write_episode({episode_, target_label(setup_.scenes[static_cast<std::size_t>(episode_) % setup_.scenes.size()]),
                      stats.length, stats.episode_return, mean_q, mean_loss, noise, env_steps_, updates_, wall_s()});
  ++episode_;
  if (o_.eval_every > 0 && (episode_ % o_.eval_every == 0 || episode_ == o_.episodes || over_budget())) {
    validate();
    if (interrupted()) return false;
  }
  if (episode_ % o_.checkpoint_every == 0 || episode_ == o_.episodes || over_budget()) save_checkpoint();
  if (!o_.quiet) {
    char extra[200];
    std::snprintf(extra, sizeof extra, "len %d ret %.0f noise %.2f |a| %.2f Q %.1f steps %ld | validation AEL/AER %s",
                  stats.length, stats.episode_return, noise, agent_.mean_action_norm(), mean_q, env_steps_,
                  last_eval_.c_str());
    progress.update(episode_ - restored_.episode, extra);
  }
  stopped_by_budget_ = over_budget();
  return true;
}

void Rtd3Run::validate() {
  const std::filesystem::path snapshot = out_ / "models" / (episode_folder(episode_) + ".avtrtd3");
  learner_.save_model(snapshot, model_info(), setup_.trained_for);
  const Aggregate validation = evaluate_validation(o_, snapshot, out_ / "eval" / episode_folder(episode_), kAgentPrefix);
  if (interrupted()) return;
  last_eval_ = record_validation(o_, log_, episode_, wall_s(), validation, snapshot, out_ / kSelectedModel, best_);
}

void Rtd3Run::save_checkpoint() {
  learner_.save_checkpoint(out_ / kRtd3CheckpointFile,
                           checkpoint_state({episode_, env_steps_, updates_, wall_s(), best_}, rng_, command_));
  learner_.save_model(out_ / kFinalModel, model_info(), setup_.trained_for);
  write_training_curves(log_.curves("rtd3 (GRU actor, RGB-D), targets " + o_.targets), out_ / "curves.png");
}

TrainResult Rtd3Run::finish() {
  TrainResult result;
  result.interrupted = interrupted();
  if (result.interrupted && episode_ > restored_.episode) save_checkpoint();
  log_.close();
  result.episodes_done = episode_;
  result.env_steps = env_steps_;
  result.updates = updates_;
  result.wall_s = wall_s();
  result.replay_bytes = replay_.memory_bytes();
  result.model = out_ / kFinalModel;
  // The held-out protocol, once, on the model chosen by validation alone.
  const nlohmann::json held_out =
      held_out_test_summary(o_, result.interrupted, out_ / kSelectedModel, out_ / "heldout", kAgentPrefix);
  const nlohmann::json summary = {{"command", command_},
                                  {"learner", "rtd3"},
                                  {"actor", to_json(setup_.spec)},
                                  {"episodes_done", result.episodes_done},
                                  {"env_steps", result.env_steps},
                                  {"updates", result.updates},
                                  {"wall_s", result.wall_s},
                                  {"interrupted", result.interrupted},
                                  {"torch_threads", torch_module().threads()},
                                  {"selected_by_validation", best_},
                                  {"stopped_by_wall_budget", stopped_by_budget_},
                                  {"held_out_test", held_out}};
  write_file_atomically(out_ / "summary.json", summary.dump(2) + "\n");
  return result;
}

}  // namespace

TrainResult train_rtd3(const TrainOptions& o) {
  const Rtd3Setup setup = checked_rtd3_setup(o);
  Rtd3Run run(o, setup);
  run.warm_up();
  run.train();
  return run.finish();
}

}  // namespace avt
