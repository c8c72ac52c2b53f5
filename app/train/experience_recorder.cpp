#include "app/train/experience_recorder.h"

#include <cassert>
#include <limits>

namespace avt {

ExperienceRecorder::ExperienceRecorder(DqnLearner& learner, FrameHistory& history, ReplayBuffer& replay,
                                       std::mt19937_64& rng, int update_every, int batch)
    : learner_(learner),
      history_(history),
      replay_(replay),
      rng_(rng),
      encoder_(learner.spec()),
      update_every_(update_every),
      batch_size_(batch) {}

void ExperienceRecorder::observe(const StepResult& result, const ChaserCommand* command) {
  encoder_.encode(result.observation, frame_);
  // The auxiliary target of this frame: the true tracking error, which the images only show.
  float aux[3];
  const Eigen::Vector3d error = (result.info.p_C_T_m - aux_r_star_m_) / kAuxiliaryScaleM;
  for (int i = 0; i < 3; ++i) aux[i] = static_cast<float>(error[i]);
  const float* floats = aux_ ? aux : nullptr;
  // First frame: a new episode in both the history and the replay.
  if (!command) {
    history_.reset(frame_);
    replay_.begin_episode(frame_, floats);
    return;
  }
  assert(command->action >= 0);
  history_.push(frame_);
  replay_.add_step(label_ ? label_() : command->action, static_cast<float>(result.reward), result.terminated, frame_,
                   nullptr, floats);
  ++env_steps_;
  // Learning: one minibatch update every update_every steps.
  if (!learning_ || env_steps_ % update_every_ != 0) return;
  replay_.sample(batch_size_, rng_, batch_, per_beta_);
  const UpdateStats stats = label_ ? learner_.imitate(batch_) : learner_.update(batch_);
  replay_.update_priorities(batch_.ids, stats.td_errors);
  ++updates_;
  loss_sum_ += stats.loss;
  ++loss_count_;
}

double ExperienceRecorder::take_mean_loss() {
  const double mean = loss_count_ > 0 ? loss_sum_ / loss_count_ : std::numeric_limits<double>::quiet_NaN();
  loss_sum_ = 0;
  loss_count_ = 0;
  return mean;
}

}  // namespace avt
