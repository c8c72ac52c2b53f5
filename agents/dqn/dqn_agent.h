#pragma once
// DRLAVT at run time (paper §IV): the last k camera frames through a trained Q-network, and
// the greedy action. Loads any file avt train writes (model file or training checkpoint), or
// several, whose Q values it averages (q_ensemble.h).
#include <filesystem>
#include <vector>

#include "agents/agent.h"
#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/q_ensemble.h"

namespace avt {

class DqnAgent : public Agent {
 public:
  // Loads now, so a bad file is an InputError before any episode starts.
  explicit DqnAgent(const std::filesystem::path& model_file);
  explicit DqnAgent(const std::vector<std::filesystem::path>& member_files);
  // "dqn-convnet-rgbd", ...; an ensemble adds its size: "dqn-convnet-rgbd-x3".
  std::string name() const override;
  void reset(const AgentContext& context) override;
  // Greedy on Q (the members' mean); the 11 values go to telemetry().q_values.
  ChaserCommand act(const Observation& observation) override;
  // The model files' "trained_for" (q_ensemble.h): actuator and its bound, camera, depth divisor.
  // A scene that differs is refused where the episode starts (agents/agent_fit.h).
  AgentRequirements requirements() const override { return q_.trained_for(); }

 private:
  QEnsemble q_;
  FrameEncoder encoder_;
  FrameHistory history_;
  Frame frame_;
  ChaserSpec chaser_;
  bool fresh_episode_ = true;  // the next frame starts the history
};

}  // namespace avt
