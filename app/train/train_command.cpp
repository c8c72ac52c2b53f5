#include "app/train/train_command.h"

#include <cstdio>
#include <sstream>

#include "agents/dqn/network_spec.h"
#include "app/common/interrupt.h"
#include "app/train/rtd3_trainer.h"
#include "app/train/trainer.h"
#include "engine/scene/enum_names.h"

namespace avt {

std::string train_command_line(const TrainOptions& o) {
  std::ostringstream c;
  c << "avt train" << (o.learner == "dqn" ? "" : " --learner " + o.learner) << " --net " << o.net << " --input " << o.input << " --targets " << o.targets << " --reward "
    << o.reward << " --actuator " << o.actuator << " --scene " << o.scene << " --episodes " << o.episodes
    << " --replay " << o.replay_capacity << " --initial " << o.initial_experiences << " --max-steps " << o.max_steps
    << " --target-update " << o.target_update_episodes << " --gamma " << o.gamma << " --lr " << o.learning_rate
    << " --batch " << o.batch << " --eps-start " << o.epsilon_start << " --eps-end " << o.epsilon_end
    << " --eps-decay " << o.epsilon_decay_episodes << " --update-every " << o.update_every << " --resolution "
    << o.resolution << " --history " << o.history << " --threads " << o.threads << " --loss " << o.loss << (o.double_dqn ? " --double" : "")
    << (o.dueling ? " --dueling" : "") << " --n-step " << o.n_step << (o.prioritized ? " --per" : "")
    << " --per-alpha " << o.per_alpha << " --per-beta " << o.per_beta << " --augment-shift " << o.augment_shift_px
    << " --augment-brightness " << o.augment_brightness << " --augment-noise " << o.augment_noise
    << " --aux-position " << o.aux_position_weight
    << " --randomise " << o.randomise << (o.previous_action ? " --previous-action" : "")
    << " --checkpoint-every "
    << o.checkpoint_every << " --eval-every " << o.eval_every << " --validate " << o.validate << " --eval-repeats " << o.eval_repeats
    << " --eval-max-steps " << o.eval_max_steps << (o.test_selected ? " --test-selected" : "")
    << (o.wall_budget_min > 0 ? " --wall-budget-min " + std::to_string(o.wall_budget_min) : "") << " --seed " << o.seed
    << " --out " << o.out << (o.init.empty() ? "" : " --init " + o.init);
  if (!o.teacher.empty())
    c << " --teacher " << o.teacher << " --teacher-start " << o.teacher_start << " --teacher-end " << o.teacher_end
      << " --teacher-loss " << o.teacher_loss;
  return c.str();
}

namespace {

// What to train, on what.
void add_subject_options(CLI::App* t, TrainOptions& o) {
  t->add_option("--learner", o.learner,
                "dqn (the paper's DQN; with --teacher, DAgger) or rtd3 (recurrent TD3: a GRU actor over --history "
                "frames flying continuous commands, critics on the true state; --eps-* set its noise std; writes "
                ".avtrtd3 files for rtd3:PATH)")
      ->check(CLI::IsMember({"dqn", "rtd3"}))->capture_default_str();
  t->add_option("--net", o.net, "Q-network")->check(CLI::IsMember(names_of(net_kind_names())))
      ->capture_default_str();
  t->add_option("--input", o.input, "Network input")->check(CLI::IsMember(names_of(input_names())))->capture_default_str();
  t->add_option("--targets", o.targets, "train (12), eval, all, single:NAME, NAME,NAME or scene (the scene's own)")
      ->capture_default_str();
  t->add_option("--reward", o.reward, "Reward: original (Eq. 13-15), no-visible (no visibility term), pm1 (+1/-1)")
      ->check(CLI::IsMember({"original", "no-visible", "pm1"}))->capture_default_str();
  t->add_option("--actuator", o.actuator, "Actuator mode")->check(CLI::IsMember(names_of(actuator_names())))
      ->capture_default_str();
  t->add_option("--scene", o.scene, "Base scene (chaser, camera, episode rules)")->capture_default_str();
  t->add_option("--out", o.out, "Run folder")->capture_default_str();
  t->add_flag("--resume", o.resume, "Continue the run in --out from its checkpoint (the replay is refilled)");
  t->add_option("--init", o.init,
                "Start from this model's (or checkpoint's) network, same architecture, instead of random weights: "
                "fine-tuning, e.g. of a DAgger student by TD; a --resume run ignores it (its checkpoint holds the weights)");
}

// Paper Table 4 and SNCOAT.
void add_paper_options(CLI::App* t, TrainOptions& o) {
  t->add_option("--episodes", o.episodes, "Training episodes")->check(CLI::Range(1, 1000000))->capture_default_str();
  t->add_option("--replay", o.replay_capacity, "Replay capacity (frames)")->check(CLI::Range(2, 10000000))
      ->capture_default_str();
  t->add_option("--initial", o.initial_experiences, "Warm-up experiences before learning")
      ->check(CLI::Range(1, 10000000))->capture_default_str();
  t->add_option("--max-steps", o.max_steps, "Steps per episode")->check(CLI::Range(1, 1000000))->capture_default_str();
  t->add_option("--target-update", o.target_update_episodes, "Episodes between target-network updates")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  t->add_option("--gamma", o.gamma, "Discount")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  t->add_option("--lr", o.learning_rate, "Adam learning rate")->check(CLI::Range(1e-8, 1.0))->capture_default_str();
  t->add_option("--batch", o.batch, "Minibatch size")->check(CLI::Range(1, 4096))->capture_default_str();
  t->add_option("--eps-start", o.epsilon_start, "Exploration at episode 0")->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  t->add_option("--eps-end", o.epsilon_end, "Exploration after the decay")->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  t->add_option("--eps-decay", o.epsilon_decay_episodes, "Episodes of linear decay (0: half of --episodes)")
      ->check(CLI::Range(0, 1000000))->capture_default_str();
}

// CPU design (agents/dqn/README.md).
void add_cpu_options(CLI::App* t, TrainOptions& o) {
  t->add_option("--update-every", o.update_every, "Environment steps per Adam step")->check(CLI::Range(1, 1000))
      ->capture_default_str();
  t->add_option("--resolution", o.resolution, "Network input side in px (0: the network's default)")
      ->check(CLI::Range(0, 256))->capture_default_str();
  t->add_option("--history", o.history, "Frames per state")->check(CLI::Range(1, 16))->capture_default_str();
  t->add_option("--threads", o.threads, "Torch threads (0: $AVT_TORCH_THREADS or 1; use 1 on a shared machine)")->check(CLI::Range(0, 64))
      ->capture_default_str();
  t->add_option("--loss", o.loss, "TD loss")->check(CLI::IsMember({"huber", "mse"}))->capture_default_str();
}

// Learner extensions.
void add_learner_options(CLI::App* t, TrainOptions& o) {
  t->add_flag("--double", o.double_dqn, "Double DQN: the online network picks the next action, the target values it");
  t->add_flag("--dueling", o.dueling, "Dueling ConvNet head: Q = V + A - mean(A)");
  t->add_option("--n-step", o.n_step, "Steps summed into each return")->check(CLI::Range(1, 100))->capture_default_str();
  t->add_flag("--per", o.prioritized, "Prioritized replay (proportional, importance-weighted)");
  t->add_option("--per-alpha", o.per_alpha, "Priority exponent")->check(CLI::Range(0.0, 1.0))->capture_default_str();
  t->add_option("--per-beta", o.per_beta, "Importance exponent at episode 0 (annealed to 1)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  t->add_option("--augment-shift", o.augment_shift_px, "Random-shift augmentation of replayed states, px (0: off)")
      ->check(CLI::Range(0, 16))->capture_default_str();
  t->add_option("--augment-brightness", o.augment_brightness,
                "Each replayed state's colour scaled by one factor from U(1-B, 1+B), depth untouched (0: off)")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  t->add_option("--aux-position", o.aux_position_weight,
                "An auxiliary head on the ConvNet predicts the true p_C_T - r* from the images during training; "
                "its squared error, times this weight, joins the loss (0: no head)")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  t->add_option("--augment-noise", o.augment_noise,
                "Gaussian noise of this std on each replayed colour pixel, intensity 0-1 (0: off)")
      ->check(CLI::Range(0.0, 0.5))->capture_default_str();
}

// Each episode's conditions, and imitation of a privileged teacher.
void add_teacher_options(CLI::App* t, TrainOptions& o) {
  t->add_option("--randomise", o.randomise,
                "Each training episode's conditions: none, perturbations (noise, delay, blur 0-4), sky (sun, "
                "Earth, eclipse, sensor models) or all; validation keeps the scene's own")
      ->check(CLI::IsMember({"none", "perturbations", "sky", "all"}))->capture_default_str();
  t->add_flag("--previous-action", o.previous_action,
              "--learner rtd3: the actor also reads the action it flew last (its own command, which the images do not "
              "show)");
  CLI::Option* teacher = t->add_option("--teacher", o.teacher,
                "Learn from this agent, which sees the true state, e.g. oracle:discrete: by imitation (DAgger; the "
                "network's outputs are then the logits of the teacher's action, not returns) or, with "
                "--teacher-loss td, by TD from its share of the flying");
  // The teacher's share means nothing without a teacher: refused (exit 2) rather than ignored.
  t->add_option("--teacher-start", o.teacher_start, "Chance the teacher flies at episode 0")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->needs(teacher);
  t->add_option("--teacher-end", o.teacher_end, "Chance the teacher flies after --eps-decay episodes")
      ->check(CLI::Range(0.0, 1.0))->capture_default_str()->needs(teacher);
  t->add_option("--teacher-loss", o.teacher_loss,
                "imitation: the network learns the teacher's label (DAgger); td: it learns by TD from the flown "
                "action and its reward, as the paper's DQN, and the teacher only chooses part of the flying")
      ->check(CLI::IsMember({"imitation", "td"}))->capture_default_str()->needs(teacher);
}

// Bookkeeping: checkpoints, validation, budget, seed.
void add_bookkeeping_options(CLI::App* t, TrainOptions& o) {
  t->add_option("--checkpoint-every", o.checkpoint_every, "Episodes between checkpoints")
      ->check(CLI::Range(1, 100000))->capture_default_str();
  t->add_option("--eval-every", o.eval_every, "Episodes between validation runs (0: none)")
      ->check(CLI::Range(0, 100000))->capture_default_str();
  t->add_option("--validate", o.validate,
                "Validation targets: train (the 12 training targets) or a comma list of them; seeds are disjoint "
                "from every evaluation protocol's, and the best validation model is the one selected")
      ->capture_default_str();
  t->add_option("--eval-repeats", o.eval_repeats, "Repeats per validation target")->check(CLI::Range(1, 1000))
      ->capture_default_str();
  t->add_option("--eval-max-steps", o.eval_max_steps, "Steps per validation episode")->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  t->add_flag("--test-selected", o.test_selected,
              "After training, run the held-out protocol (6 targets x 20) once on the selected model");
  t->add_option("--wall-budget-min", o.wall_budget_min,
                "Stop after this many minutes of wall time, then validate the last model (0: none); for "
                "comparisons at an equal budget")
      ->check(CLI::Range(0.0, 1e6));
  t->add_option("--seed", o.seed, "Training seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  t->add_flag("--quiet", o.quiet, "No progress line");
}

}  // namespace

void add_train_command(CLI::App& app, TrainOptions& o) {
  CLI::App* t = app.add_subcommand("train", "Train a DQN agent (paper Table 4 defaults) -> model.avtdqn, logs, curves");
  add_subject_options(t, o);
  add_paper_options(t, o);
  add_cpu_options(t, o);
  add_learner_options(t, o);
  add_teacher_options(t, o);
  add_bookkeeping_options(t, o);
}

int train_command(const TrainOptions& o) {
  const TrainResult r = o.learner == "rtd3" ? train_rtd3(o) : train_dqn(o);
  std::printf("train %s %s: %d episodes, %ld env steps, %ld updates, %.0f s, replay %.0f MB -> %s%s\n", o.learner == "rtd3" ? "rtd3" : o.net.c_str(),
              o.input.c_str(), r.episodes_done, r.env_steps, r.updates, r.wall_s, r.replay_bytes / 1e6,
              r.model.string().c_str(), r.interrupted ? " (interrupted: --resume continues)" : "");
  return r.interrupted ? kExitInterrupted : 0;
}

}  // namespace avt
