#include "app/train/trainer.h"

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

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
#include "app/train/teacher_mix_agent.h"
#include "app/train/training_conditions.h"
#include "app/train/validation_eval.h"
#include "app/train/validation_selection.h"
#include "app/train/training_log.h"
#include "app/train/training_schedule.h"
#include "app/train/training_scene.h"
#include "engine/env/environment.h"
#include "engine/env/episode_seeds.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

using Clock = std::chrono::steady_clock;
constexpr const char* kCheckpointFile = "checkpoint.avtdqn";

// Imitation: the teacher's share of the flying (DAgger's beta), over the same decay.
double teacher_share_at(const TrainOptions& o, int episode) {
  return o.teacher_start + (o.teacher_end - o.teacher_start) * decay_progress(o, episode);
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
  spec.aux_outputs = o.aux_position_weight > 0 ? 3 : 0;
  if (spec.aux_outputs > 0 && spec.net != QNetKind::ConvNet)
    throw InputError("command line", "--aux-position", "applies to --net convnet only (got " + o.net + ")");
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
  config.augment_brightness = o.augment_brightness;
  config.augment_noise = o.augment_noise;
  config.aux_weight = o.aux_position_weight;
  return config;
}

// Prioritized replay's importance exponent: linear from --per-beta at episode 0 to 1 at the end.
double per_beta_at(const TrainOptions& o, int episode) {
  return o.per_beta + (1.0 - o.per_beta) * std::min(1.0, static_cast<double>(episode) / std::max(1, o.episodes));
}

// Everything that can be a user's mistake, checked before any work.
struct TrainingSetup {
  std::vector<SceneSpec> scenes;  // cycled one episode each
  NetworkSpec spec;
  nlohmann::json trained_for;     // the scene requirements every model file records
  LearnerConfig config;
  ConditionDraw conditions = ConditionDraw::None;  // each training episode's perturbations and sky
};

TrainingSetup checked_setup(const TrainOptions& o) {
  TrainingSetup setup;
  setup.scenes = training_scenes(o);
  setup.spec = network_spec(o, setup.scenes.front());
  // Every model file says which scene it fits (the training scenes share chaser and camera).
  setup.trained_for = to_json(requirements_of(setup.scenes.front()));
  setup.config = learner_config(o);
  setup.conditions = parse_condition_draw(o.randomise);
  if (o.labels_from_teacher() && o.prioritized)
    throw InputError("command line", "--per", "has no TD error to prioritise by under --teacher (imitation)");
  if (o.eval_every > 0) validation_targets(o.validate);  // a held-out target here is an error
  if (o.replay_capacity < o.batch + 2 * setup.spec.history)
    throw InputError("command line", "--replay", "must hold at least batch + 2 x history frames");
  torch_module().configure_threads(o.threads);
  if (o.resume && !std::filesystem::exists(std::filesystem::path(o.out) / kCheckpointFile))
    throw InputError((std::filesystem::path(o.out) / kCheckpointFile).string(), "--resume", "no checkpoint to resume from");
  return setup;
}

// The counters and exploration stream a checkpoint restores into `learner` and `rng`.
TrainingCounters resumed_counters(const TrainOptions& o, DqnLearner& learner, std::mt19937_64& rng) {
  if (!o.resume) return {};
  return restored_counters(learner.load_checkpoint(std::filesystem::path(o.out) / kCheckpointFile), rng);
}

// One training run: the learner, replay and agent, stepped as warm-up, training episodes
// (each with its validation and checkpoint) and the closing summary.
class TrainingRun {
 public:
  TrainingRun(const TrainOptions& o, const TrainingSetup& setup);

  // Fills the replay before learning.
  void warm_up();
  // Training episodes until the count, an interrupt or the wall budget ends them.
  void train();
  // The last checkpoint when interrupted, the held-out test if asked, summary.json.
  TrainResult finish();

 private:
  // One episode and its bookkeeping; false when an interrupt cut it or its validation.
  bool train_episode(ProgressLine& progress);
  // Validation of the greedy policy (files under eval/epNNNN); the best one is the selected model.
  void validate();
  void save_checkpoint();
  nlohmann::json summary(const TrainResult& result, const nlohmann::json& held_out) const;
  // The environment of episode `index` (its target, in cycle), under the conditions `seed` draws.
  Environment& env_for(long index, std::uint64_t seed);
  // The model files' info: episodes, command and, for a student, its teacher.
  nlohmann::json model_info() const;
  double wall_s() const { return restored_.wall_s + std::chrono::duration<double>(Clock::now() - t0_).count(); }
  // A wall-clock budget ends the run early, as a finished one: its last model is validated.
  bool over_budget() const { return o_.wall_budget_min > 0 && wall_s() >= 60.0 * o_.wall_budget_min; }

  const TrainOptions& o_;
  const TrainingSetup& setup_;
  const std::filesystem::path out_;
  DqnLearner learner_;
  std::mt19937_64 rng_;
  const TrainingCounters restored_;
  const std::string command_;
  ReplayBuffer replay_;
  FrameHistory history_;
  std::unique_ptr<EpsilonGreedyAgent> agent_;  // a TeacherMixAgent under --teacher
  TeacherMixAgent* student_ = nullptr;         // agent_ as the student, under --teacher
  ExperienceRecorder recorder_;
  std::vector<std::unique_ptr<Environment>> envs_;
  TrainingLog log_;
  const std::string title_;
  const Clock::time_point t0_ = Clock::now();
  int episode_ = 0;
  nlohmann::json best_;
  std::string last_eval_ = "-";
  double agent_s_ = 0, env_s_ = 0;  // s, acting and env.step this run
  bool stopped_by_budget_ = false;
};

TrainingRun::TrainingRun(const TrainOptions& o, const TrainingSetup& setup)
    : o_(o),
      setup_(setup),
      out_(o.out),
      learner_(setup.spec, setup.config, o.seed),
      rng_(o.seed ^ 0x5DEECE66DULL),
      restored_(resumed_counters(o, learner_, rng_)),
      command_(prepared_run_folder(o)),
      replay_(setup.spec, static_cast<std::size_t>(o.replay_capacity),
              ReplayOptions{o.n_step, o.gamma, o.prioritized, o.per_alpha, 1e-3, setup.spec.aux_outputs}),
      history_(setup.spec),
      agent_(o.teacher.empty() ? std::make_unique<EpsilonGreedyAgent>(learner_, history_, rng_)
                               : std::make_unique<TeacherMixAgent>(o.teacher, o.labels_from_teacher(), learner_, history_, rng_)),
      recorder_(learner_, history_, replay_, rng_, o.update_every, o.batch),
      envs_(setup.scenes.size()),
      log_(out_, restored_.episode),
      title_(o.net + " " + o.input + ", " + o.reward + " reward, targets " + o.targets),
      episode_(restored_.episode),
      best_(restored_.best) {
  recorder_.restore_counts(restored_.env_steps, restored_.updates);
  if (setup.spec.aux_outputs > 0) recorder_.set_auxiliary(setup.scenes.front().episode.r_star_m);
  // Fine-tuning starts from another run's network; a resumed run's checkpoint already holds it.
  if (!o.init.empty() && !o.resume) learner_.initialise_from(o.init);
  if (!o.teacher.empty()) {
    student_ = static_cast<TeacherMixAgent*>(agent_.get());
    // Under --teacher-loss td the replay keeps the flown action and the TD loss: the teacher
    // only guides exploration, and the outputs stay returns.
    if (o.labels_from_teacher())
      recorder_.set_imitation([student = student_] { return student->teacher_action(); });
  }
  if (!o.quiet)
    std::fprintf(stderr, "train %s %s: %zu targets, replay %d frames = %.0f MB, input %dx%dx%d, %d threads%s\n",
                 o.net.c_str(), o.input.c_str(), setup.scenes.size(), o.replay_capacity, replay_.memory_bytes() / 1e6,
                 setup.spec.input_channels(), setup.spec.resolution_px, setup.spec.resolution_px,
                 torch_module().threads(),
                 o.resume ? (", resuming at episode " + std::to_string(restored_.episode)).c_str() : "");
}

Environment& TrainingRun::env_for(long index, std::uint64_t seed) {
  auto& env = envs_[static_cast<std::size_t>(index) % envs_.size()];
  const SceneSpec& scene = setup_.scenes[static_cast<std::size_t>(index) % setup_.scenes.size()];
  if (!env) env = std::make_unique<Environment>(scene);
  // One compiled world per target; only the conditions change between its episodes.
  if (setup_.conditions != ConditionDraw::None) env->change_conditions(episode_conditions(scene, setup_.conditions, seed));
  return *env;
}

nlohmann::json TrainingRun::model_info() const {
  nlohmann::json info = {{"episodes", episode_}, {"command", command_}, {"randomise", o_.randomise}};
  if (o_.labels_from_teacher())
    info["trained_by"] = "imitation (DAgger) of " + o_.teacher + "; the outputs are logits, not returns";
  else if (student_)
    info["trained_by"] = "DQN by TD (reinforcement); " + o_.teacher + " flew a share of the training decisions";
  return info;
}

void TrainingRun::warm_up() {
  // Uniform actions; on resume the restored policy at its restored epsilon, since the replay
  // itself is not saved.
  // A student's warm-up is the teacher's flying at its share (all of it when fresh).
  agent_->set_epsilon(o_.resume ? epsilon_at(o_, restored_.episode) : 1.0);
  if (student_) student_->set_teacher_share(teacher_share_at(o_, restored_.episode));
  const auto observe = [&](const StepResult& r, const ChaserCommand* c) { recorder_.observe(r, c); };
  for (long w = 0; static_cast<int>(replay_.size()) < o_.initial_experiences && !interrupted(); ++w) {
    const std::uint64_t seed = warmup_seed(o_.seed, w, restored_.episode);
    run_headless_episode(env_for(w, seed), *agent_, seed, o_.max_steps, observe);
  }
  recorder_.set_learning(true);
}

void TrainingRun::train() {
  // Cycle the targets, decay epsilon, sync the target network, validate, checkpoint.
  ProgressLine progress("train " + o_.net + " " + o_.input, o_.episodes - restored_.episode, "episodes");
  while (episode_ < o_.episodes && !interrupted() && !stopped_by_budget_)
    if (!train_episode(progress)) break;
  progress.finish();
}

bool TrainingRun::train_episode(ProgressLine& progress) {
  const double epsilon = epsilon_at(o_, episode_);
  agent_->set_epsilon(epsilon);
  if (student_) student_->set_teacher_share(teacher_share_at(o_, episode_));
  recorder_.set_per_beta(per_beta_at(o_, episode_));
  const auto observe = [&](const StepResult& r, const ChaserCommand* c) { recorder_.observe(r, c); };
  const std::uint64_t seed = episode_seed(o_.seed, episode_);
  const EpisodeStats stats = run_headless_episode(env_for(episode_, seed), *agent_, seed, o_.max_steps, observe);
  if (stats.interrupted) return false;
  agent_s_ += stats.agent_seconds;
  env_s_ += stats.env_seconds;
  log_.write_episode({episode_, target_label(setup_.scenes[episode_ % setup_.scenes.size()]), stats.length,
                      stats.episode_return, agent_->mean_max_q(), recorder_.take_mean_loss(), epsilon,
                      recorder_.env_steps(), recorder_.updates(), wall_s()});
  ++episode_;
  if (episode_ % o_.target_update_episodes == 0) learner_.sync_target();
  if (o_.eval_every > 0 && (episode_ % o_.eval_every == 0 || episode_ == o_.episodes || over_budget())) {
    validate();
    if (interrupted()) return false;
  }
  if (episode_ % o_.checkpoint_every == 0 || episode_ == o_.episodes || over_budget()) save_checkpoint();
  if (!o_.quiet) {
    char extra[200];
    char imitation[64] = "";
    if (student_)
      std::snprintf(imitation, sizeof imitation, " teacher %.2f agree %.2f", teacher_share_at(o_, episode_ - 1),
                    student_->agreement());
    std::snprintf(extra, sizeof extra, "len %d ret %.0f eps %.2f%s Q %.1f steps %ld | validation AEL/AER %s",
                  stats.length, stats.episode_return, epsilon, imitation, agent_->mean_max_q(), recorder_.env_steps(),
                  last_eval_.c_str());
    progress.update(episode_ - restored_.episode, extra);
  }
  stopped_by_budget_ = over_budget();
  return true;
}

void TrainingRun::validate() {
  const std::filesystem::path snapshot = out_ / "models" / (episode_folder(episode_) + ".avtdqn");
  learner_.save_model(snapshot, model_info(), setup_.trained_for);
  const Aggregate validation = evaluate_validation(o_, snapshot, out_ / "eval" / episode_folder(episode_));
  if (interrupted()) return;
  last_eval_ = record_validation(o_, log_, episode_, wall_s(), validation, snapshot, out_ / kSelectedModelFile, best_);
}

void TrainingRun::save_checkpoint() {
  learner_.save_checkpoint(
      out_ / kCheckpointFile,
      checkpoint_state({episode_, recorder_.env_steps(), recorder_.updates(), wall_s(), best_}, rng_, command_));
  learner_.save_model(out_ / kFinalModelFile, model_info(), setup_.trained_for);
  write_training_curves(log_.curves(title_), out_ / "curves.png");
}

TrainResult TrainingRun::finish() {
  // An interrupted run keeps what it finished: checkpoint at the last whole episode.
  TrainResult result;
  result.interrupted = interrupted();
  if (result.interrupted && episode_ > restored_.episode) save_checkpoint();
  log_.close();
  result.episodes_done = episode_;
  result.env_steps = recorder_.env_steps();
  result.updates = recorder_.updates();
  result.wall_s = wall_s();
  result.replay_bytes = replay_.memory_bytes();
  result.model = out_ / kFinalModelFile;
  // The held-out protocol, once, on the model chosen by validation alone.
  const nlohmann::json held_out =
      held_out_test_summary(o_, result.interrupted, out_ / kSelectedModelFile, out_ / "heldout");
  write_file_atomically(out_ / "summary.json", summary(result, held_out).dump(2) + "\n");
  return result;
}

nlohmann::json TrainingRun::summary(const TrainResult& result, const nlohmann::json& held_out) const {
  const double run_s = std::chrono::duration<double>(Clock::now() - t0_).count();
  return {
      {"command", command_},
      {"network", to_json(setup_.spec)},
      {"episodes_done", result.episodes_done},
      {"env_steps", result.env_steps},
      {"updates", result.updates},
      {"wall_s", result.wall_s},
      {"interrupted", result.interrupted},
      {"torch_threads", torch_module().threads()},
      {"selected_by_validation", best_},
      {"stopped_by_wall_budget", stopped_by_budget_},
      {"held_out_test", held_out},
      {"replay", {{"capacity_frames", o_.replay_capacity}, {"frame_bytes", setup_.spec.frame_bytes()},
                  {"memory_bytes", result.replay_bytes}}},
      // This part's wall time split: act (forward + epsilon), env.step, and the rest (encode,
      // replay, Adam steps, warm-up, logs, evaluations).
      {"this_run_s",
       {{"total", run_s}, {"act", agent_s_}, {"env", env_s_}, {"learn_and_other", run_s - agent_s_ - env_s_}}},
  };
}

}  // namespace

TrainResult train_dqn(const TrainOptions& o) {
  const TrainingSetup setup = checked_setup(o);
  TrainingRun run(o, setup);
  run.warm_up();
  run.train();
  return run.finish();
}

}  // namespace avt
