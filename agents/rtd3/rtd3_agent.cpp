#include "agents/rtd3/rtd3_agent.h"

#include <algorithm>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/model_requirements.h"
#include "agents/rtd3/rtd3_learner.h"
#include "engine/env/action_set.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {

// The file's actor spec, after checking it holds a recurrent TD3 actor.
ActorSpec checked_spec(const CheckpointFile& file, const std::filesystem::path& path) {
  const std::string kind = file.header.value("kind", "");
  if (kind != kRtd3ModelKind && kind != kRtd3TrainingKind)
    throw InputError(path.string(), "kind",
                     "is \"" + kind + "\", not a recurrent TD3 file written by avt train --learner rtd3 (a DQN file "
                     "loads with dqn:PATH)");
  if (!file.header.contains("actor")) throw InputError(path.string(), "actor", "is missing");
  return actor_spec_from_json(file.header.at("actor"), path.string());
}

}  // namespace

Rtd3Agent::Rtd3Agent(const std::filesystem::path& path)
    : Rtd3Agent(path, read_checkpoint_file(path)) {}

Rtd3Agent::Rtd3Agent(const std::filesystem::path& path, const CheckpointFile& file)
    : spec_(checked_spec(file, path)),
      trained_for_(requirements_from_header(file.header, path.string())),
      actor_(torch_module().make_actor(spec_, std::nullopt)),
      encoder_(spec_.frame_spec()),
      history_(spec_.frame_spec()) {
  actor_->load(checkpoint_section(file, "actor", path), path.string(), "actor");
}

void Rtd3Agent::reset(const AgentContext& context) {
  chaser_ = context.chaser;
  fresh_episode_ = true;
  std::fill(std::begin(last_action_), std::end(last_action_), 0.0f);
}

ChaserCommand Rtd3Agent::act(const Observation& observation) {
  // The frame joins the window (filling it at the episode's first step), then the actor.
  encoder_.encode(observation, frame_);
  history_.take(frame_, fresh_episode_);
  const std::vector<float> a = actor_->actions(history_.state().data(), 1, last_action_);
  std::copy(a.begin(), a.begin() + 3, last_action_);
  return command_from_continuous(Eigen::Vector3d(a[0], a[1], a[2]), chaser_);
}

}  // namespace avt
