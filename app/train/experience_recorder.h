#pragma once
// The StepObserver of a training episode: encodes each new frame once, feeds it to the
// acting history and to the replay buffer with the step that led to it, and runs one Adam
// step every `update_every` environment steps once learning is on. Under imitation the
// replay stores a teacher's label in place of the flown action, and the Adam step is the
// learner's imitation loss instead of the TD loss.
#include <functional>
#include <random>

#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/replay_buffer.h"
#include "engine/env/observation.h"
#include "engine/env/chaser_command.h"

namespace avt {

class ExperienceRecorder {
 public:
  ExperienceRecorder(DqnLearner& learner, FrameHistory& history, ReplayBuffer& replay, std::mt19937_64& rng,
                     int update_every, int batch);
  // Called by run_episode after reset (command == nullptr) and after every step.
  void observe(const StepResult& result, const ChaserCommand* command);

  void set_learning(bool learning) { learning_ = learning; }
  // Imitation: `label` gives the teacher's action for the step just taken.
  void set_imitation(std::function<int()> label) { label_ = std::move(label); }
  // Prioritized replay's importance exponent for the coming updates.
  void set_per_beta(double beta) { per_beta_ = beta; }
  // Mean loss of the updates since the last call (NaN when none ran); per episode.
  double take_mean_loss();
  long env_steps() const { return env_steps_; }
  long updates() const { return updates_; }
  // Counters of a resumed run.
  void restore_counts(long env_steps, long updates) { env_steps_ = env_steps, updates_ = updates; }

 private:
  DqnLearner& learner_;
  FrameHistory& history_;
  ReplayBuffer& replay_;
  std::mt19937_64& rng_;
  FrameEncoder encoder_;
  Frame frame_;
  ReplayBatch batch_;
  int update_every_;
  int batch_size_;
  bool learning_ = false;
  std::function<int()> label_;  // the teacher's label of each step (imitation), or empty
  double per_beta_ = 0.4;
  long env_steps_ = 0;      // steps recorded over the run
  long updates_ = 0;        // Adam steps over the run
  double loss_sum_ = 0;
  long loss_count_ = 0;
};

}  // namespace avt
