#pragma once
// The RAMAVT-style row at run time (issue 30): the last `window` camera frames through the
// recurrent actor trained by avt train --learner rtd3, whose output in [-1, 1]^3 is the
// velocity command over its bound. rtd3:PATH loads a model file or a training checkpoint.
//
// Failure policy: a missing, corrupt or foreign file is an InputError (exit 2) before any
// episode; a scene whose actuator or camera differs from the file's trained_for is refused
// where the episode starts (agents/agent_fit.h).
#include <filesystem>
#include <memory>

#include "agents/agent.h"
#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/frame_encoder.h"
#include "agents/dqn/frame_history.h"
#include "agents/dqn/torch_module.h"

namespace avt {

class Rtd3Agent : public Agent {
 public:
  explicit Rtd3Agent(const std::filesystem::path& model_file);
  std::string name() const override { return "rtd3-gru-rgbd"; }
  void reset(const AgentContext& context) override;
  ChaserCommand act(const Observation& observation) override;
  AgentRequirements requirements() const override { return trained_for_; }

 private:
  Rtd3Agent(const std::filesystem::path& path, const CheckpointFile& file);

  ActorSpec spec_;
  AgentRequirements trained_for_;
  std::unique_ptr<ActorBackend> actor_;  // in the LibTorch module
  FrameEncoder encoder_;
  FrameHistory history_;
  Frame frame_;
  ChaserSpec chaser_;
  bool fresh_episode_ = true;  // the next frame starts the window
  float last_action_[3] = {0, 0, 0};  // the action flown last, in [-1, 1] (zero at the start)
};

}  // namespace avt
