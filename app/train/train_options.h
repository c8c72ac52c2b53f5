#pragma once
// Everything `avt train` takes: the paper's Table 4 configuration (plus SNCOAT's Adam, batch
// and epsilon), and the CPU design choices of agents/dqn/README.md.
#include <cstdint>
#include <string>

namespace avt {

struct TrainOptions {
  // What to train, on what.
  std::string learner = "dqn";                        // dqn (paper §IV; --teacher: DAgger) | rtd3 (recurrent TD3, continuous)
  std::string net = "convnet";                        // convnet | resnet18 | resnet34 | resnet50
  std::string input = "rgbd";                         // color | rgbd
  std::string targets = "train";                      // train | eval | all | single:NAME | NAME,NAME | scene
  std::string reward = "original";                    // original | no-visible | pm1 (reward_variant.h)
  std::string actuator = "position";                  // force | velocity | position (the paper: position)
  std::string scene = "scenes/experiments/base.json"; // base scene: chaser, camera, episode rules
  std::string out = "runs/dqn";                       // run folder
  bool resume = false;                                // continue from out/checkpoint.avtdqn
  std::string init;                                   // model or checkpoint whose online network starts a fresh
                                                      // run (fine-tuning); empty: random weights from --seed

  // Paper Table 4 and SNCOAT.
  int episodes = 300;                 // training episodes
  int replay_capacity = 50000;        // frames held by the replay buffer
  int initial_experiences = 10000;    // steps of the warm-up policy before learning starts
  int max_steps = 1000;               // steps, per episode
  int target_update_episodes = 10;    // episodes between target-network updates
  double gamma = 0.99;                // unitless, discount
  double learning_rate = 1e-4;        // Adam step size
  int batch = 32;                     // transitions per update
  double epsilon_start = 0.9;         // unitless, exploration at episode 0
  double epsilon_end = 0.1;           // unitless, exploration after the decay
  int epsilon_decay_episodes = 0;     // episodes of linear decay (0: half of `episodes`)

  // CPU design (agents/dqn/README.md).
  int update_every = 4;               // env steps per Adam step
  int resolution = 0;                 // px, network input side (0: the network's default)
  int history = 4;                    // frames per state
  int threads = 2;                    // torch intra-op threads (0: $AVT_TORCH_THREADS or 1); 1 on a shared machine
  std::string loss = "huber";         // huber | mse

  // Learner extensions (agents/dqn/README.md, "Learner extensions"); all off by default
  // until the ablation chooses.
  bool double_dqn = false;            // Double DQN targets
  bool dueling = false;               // dueling ConvNet head
  int n_step = 1;                     // steps per return
  bool prioritized = false;           // prioritized replay
  double per_alpha = 0.6;             // unitless, priority exponent
  double per_beta = 0.4;              // unitless, importance exponent at episode 0, annealed to 1
  int augment_shift_px = 0;           // px, random-shift augmentation of replayed states (0: off)
  double augment_brightness = 0;      // unitless, half-range of the replayed states' colour scale (0: off)
  double augment_noise = 0;           // std of the noise on replayed colour pixels, [0, 1] units (0: off)
  double aux_position_weight = 0;     // unitless, weight of the auxiliary p_C_T head's loss (0: no head)

  // What a training episode looks like and who labels it (app/train/training_conditions.h,
  // app/train/teacher_mix_agent.h).
  std::string randomise = "none";     // none | perturbations | sky | all: each episode's conditions
  std::string teacher;                // agent spec to imitate (DAgger), e.g. oracle:discrete; empty: DQN by TD
  double teacher_start = 1.0;         // unitless, chance the teacher flies at episode 0
  double teacher_end = 0.0;           // unitless, that chance after the decay (--eps-decay's episodes)
  std::string teacher_loss = "imitation";  // imitation (DAgger: the teacher's label) | td (DQN by TD on the flown
                                           // action and its reward: the teacher only guides exploration)
  bool previous_action = false;       // --learner rtd3: the actor also reads the action it flew last

  // True when the replay stores the teacher's label and the loss is imitation (DAgger); false
  // for DQN by TD, with or without a teacher guiding part of the flying.
  bool labels_from_teacher() const { return !teacher.empty() && teacher_loss == "imitation"; }

  // Bookkeeping.
  int checkpoint_every = 10;          // episodes between checkpoints (and curve redraws)
  int eval_every = 25;                // episodes between validation runs (0: never)
  std::string validate = "train";     // validation targets: train, or training-split models (never held out)
  int eval_repeats = 1;               // repeats per validation target
  int eval_max_steps = 1000;          // steps, per validation episode
  bool test_selected = false;         // after training, run the held-out protocol once on the chosen model
  double wall_budget_min = 0;         // min, stop training after this wall time (0: none); for ablations at equal cost
  std::uint64_t seed = 0;             // training seed (weights, exploration, episodes)
  bool quiet = false;                 // no progress line
};

// The command that reproduces `options`, every flag spelled out (written to command.txt).
std::string train_command_line(const TrainOptions& options);

}  // namespace avt
