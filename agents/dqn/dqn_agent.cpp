#include "agents/dqn/dqn_agent.h"

#include "engine/env/action_set.h"

namespace avt {

DqnAgent::DqnAgent(const std::filesystem::path& model_file)
    : model_(QModel::load(model_file)), encoder_(model_->spec()), history_(model_->spec()) {}

std::string DqnAgent::name() const {
  return std::string("dqn-") + to_string(model_->spec().net) + "-" + to_string(model_->spec().input);
}

void DqnAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  fresh_episode_ = true;
}

ChaserCommand DqnAgent::act(const Observation& observation) {
  // The frame joins the history (filling it at the episode's first step), then Q(s, .).
  encoder_.encode(observation, frame_);
  if (fresh_episode_) {
    history_.reset(frame_);
    fresh_episode_ = false;
  } else {
    history_.push(frame_);
  }
  const std::vector<float> q = model_->q_values(history_.state().data());
  telemetry_.q_values.assign(q.begin(), q.end());
  return command_from_action(greedy_action(q.data(), kActionCount), chaser_);
}

}  // namespace avt
