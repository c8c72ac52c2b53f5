#include "agents/dqn/dqn_agent.h"

#include "engine/env/action_set.h"

namespace avt {

DqnAgent::DqnAgent(const std::filesystem::path& model_file)
    : DqnAgent(std::vector<std::filesystem::path>{model_file}) {}

DqnAgent::DqnAgent(const std::vector<std::filesystem::path>& member_files)
    : q_(member_files), encoder_(q_.spec()), history_(q_.spec()) {}

std::string DqnAgent::name() const {
  const std::string single = std::string("dqn-") + to_string(q_.spec().net) + "-" + to_string(q_.spec().input);
  return q_.size() == 1 ? single : single + "-x" + std::to_string(q_.size());
}

void DqnAgent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  fresh_episode_ = true;
}

ChaserCommand DqnAgent::act(const Observation& observation) {
  // The frame joins the history (filling it at the episode's first step), then Q(s, .).
  encoder_.encode(observation, frame_);
  history_.take(frame_, fresh_episode_);
  const std::vector<float> q = q_.q_values(history_.state().data());
  telemetry_.q_values.assign(q.begin(), q.end());
  return command_from_action(greedy_action(q.data(), kActionCount), chaser_);
}

}  // namespace avt
