#pragma once
// The StepObserver of a training episode: encodes each new frame once, feeds it to the
// acting history and to the replay buffer with the step that led to it, and runs one Adam
// step every `update_every` environment steps once learning is on. Under imitation the
// replay stores a teacher's label in place of the flown action, and the Adam step is the
// learner's imitation loss instead of the TD loss. With an auxiliary head, each frame is
// stored with its true tracking error (p_C_T - r*) / kAuxiliaryScaleM, the head's target.
#include <Eigen/Core>
#include <functional>
#include <random>

#include "agents/dqn/dqn_learner.h"
#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/replay_buffer.h"
#include "engine/env/observation.h"
#include "engine/env/chaser_command.h"

namespace avt {

// m, the scale of the auxiliary target: the tracking error in units of r*'s 5 m range.
inline constexpr double kAuxiliaryScaleM = 5.0;

class ExperienceRecorder {
 public:
  ExperienceRecorder(DqnLearner& learner, FrameHistory& history, ReplayBuffer& replay, std::mt19937_64& rng,
                     int update_every, int batch);
  // Called by run_episode after reset (command == nullptr) and after every step.
  void observe(const StepResult& result, const ChaserCommand* command);

  void set_learning(bool learning) { learning_ = learning; }
  // Imitation: `label` gives the teacher's action for the step just taken.
  void set_imitation(std::function<int()> label) { label_ = std::move(label); }
  // The auxiliary head's target from now on: every frame stored with (p_C_T - r_star) / kAuxiliaryScaleM,
  // for a replay made with three frame floats.
  void set_auxiliary(const Eigen::Vector3d& r_star_m) { aux_r_star_m_ = r_star_m, aux_ = true; }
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
  bool aux_ = false;            // frames carry the auxiliary target
  Eigen::Vector3d aux_r_star_m_ = Eigen::Vector3d::Zero();  // m, r* of the auxiliary target
  double per_beta_ = 0.4;
  long env_steps_ = 0;      // steps recorded over the run
  long updates_ = 0;        // Adam steps over the run
  double loss_sum_ = 0;
  long loss_count_ = 0;
};

}  // namespace avt
