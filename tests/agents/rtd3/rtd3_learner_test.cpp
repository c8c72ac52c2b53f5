// The recurrent TD3 (agents/rtd3): where the right answer is known, its critics learn the
// value and its actor the action that value prefers; a model file flies the same actions
// through rtd3:PATH, and files of the other kind are refused with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "agents/dqn/dqn_learner.h"
#include "agents/registry.h"
#include "agents/rtd3/rtd3_agent.h"
#include "agents/rtd3/rtd3_learner.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

namespace fs = std::filesystem;

// A 32 px actor over 2 frames: small enough to learn in a few hundred steps.
ActorSpec small_actor() {
  ActorSpec spec;
  spec.window = 2;
  spec.resolution_px = 32;
  return spec;
}

// A one-step problem: any state, reward -|a - a*|^2, then the episode ends. Q(s, a) is the
// reward itself, and the best action is a* whatever the images show.
ReplayBatch bandit_batch(const ActorSpec& spec, const Eigen::Vector3f& best, std::mt19937_64& rng, int size) {
  const NetworkSpec frames = spec.frame_spec();
  std::uniform_real_distribution<float> unit(-1, 1);
  ReplayBatch batch;
  batch.size = size;
  for (int i = 0; i < size * frames.state_bytes(); ++i) {
    batch.states.push_back(static_cast<std::uint8_t>(rng()));
    batch.next_states.push_back(static_cast<std::uint8_t>(rng()));
  }
  for (int b = 0; b < size; ++b) {
    const Eigen::Vector3f a(unit(rng), unit(rng), unit(rng));
    for (int i = 0; i < 3; ++i) batch.action_floats.push_back(a[i]);
    // The privileged state (4 floats), then the previous action when the actor reads it.
    const int floats = 4 + (spec.previous_action ? 3 : 0);
    for (int i = 0; i < floats; ++i) {
      batch.frame_floats.push_back(unit(rng));
      batch.next_frame_floats.push_back(unit(rng));
    }
    batch.rewards.push_back(-(a - best).squaredNorm());
    batch.terminal.push_back(1.0f);
  }
  return batch;
}

// With and without the previous action as an input.
class Rtd3Bandit : public ::testing::TestWithParam<bool> {};

Rtd3Config bandit_config() {
  Rtd3Config config;
  config.critic_state_size = 4;
  config.actor_learning_rate = 1e-3;
  config.critic_learning_rate = 1e-3;
  return config;
}

TEST_P(Rtd3Bandit, TheActorLearnsTheActionItsCriticsPrefer) {
  ActorSpec spec = small_actor();
  spec.previous_action = GetParam();
  Rtd3Learner learner(spec, bandit_config(), 7);
  const Eigen::Vector3f best(0.5f, -0.3f, 0.2f);
  std::mt19937_64 rng(11);
  Rtd3Stats stats;
  for (int step = 0; step < 400; ++step) stats = learner.update(bandit_batch(spec, best, rng, 32));
  // The critics fit -|a - a*|^2 (its variance over uniform actions is about 1).
  EXPECT_LT(stats.critic_loss, 0.05);
  // The actor, on windows it has never seen, flies a* within 0.1 on each axis.
  const ReplayBatch fresh = bandit_batch(spec, best, rng, 4);
  const std::vector<float> previous(12, 0.3f);
  const std::vector<float> actions = learner.actions(fresh.states.data(), 4, previous.data());
  for (int b = 0; b < 4; ++b)
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(actions[3 * b + i], best[i], 0.1) << "window " << b << " axis " << i;
}

INSTANTIATE_TEST_SUITE_P(PreviousAction, Rtd3Bandit, ::testing::Bool());

TEST(Rtd3Learner, AModelFileFliesTheLearnersActionsAndResumesFromACheckpoint) {
  ActorSpec spec = small_actor();
  spec.previous_action = true;
  Rtd3Learner learner(spec, bandit_config(), 3);
  std::mt19937_64 rng(5);
  for (int step = 0; step < 20; ++step) learner.update(bandit_batch(spec, Eigen::Vector3f(0.9f, 0, 0), rng, 8));
  const fs::path dir = fs::temp_directory_path() / "avt_rtd3_files";
  fs::create_directories(dir);
  const nlohmann::json trained_for = {{"actuator", "velocity"}, {"action_scale", 5.0}};
  learner.save_model(dir / "model.avtrtd3", {{"episodes", 1}}, trained_for);
  learner.save_checkpoint(dir / "checkpoint.avtrtd3", {{"episode", 1}});

  // The agent's command is the actor's action times the velocity bound.
  auto agent = make_agent("rtd3:" + (dir / "model.avtrtd3").string());
  ASSERT_TRUE(agent->requirements().actuator.has_value());
  EXPECT_EQ(*agent->requirements().actuator, ActuatorMode::Velocity);
  AgentContext context;
  context.chaser.actuator = ActuatorMode::Velocity;
  agent->reset(context);
  Observation observation;
  observation.rgb = Image8u3(32, 32);
  observation.depth_m = Image32f1(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      for (int c = 0; c < 3; ++c) observation.rgb.row(y)[3 * x + c] = static_cast<std::uint8_t>(8 * x + 40 * c);
      observation.depth_m.row(y)[x] = 3.0f + 0.1f * y;
    }
  const ChaserCommand command = agent->act(observation);
  // The same frame twice is the window the agent holds at its first step.
  std::vector<std::uint8_t> window;
  {
    Frame frame;
    FrameEncoder(spec.frame_spec()).encode(observation, frame);
    window.insert(window.end(), frame.begin(), frame.end());
    window.insert(window.end(), frame.begin(), frame.end());
  }
  const std::vector<float> a = learner.actions(window.data(), 1);  // nullptr: zeros, as at an episode's start
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(command.u_B[i], a[i] * context.chaser.max_speed_mps, 1e-5) << i;
  // Its next decision reads the same window (the frame again) and the action it just flew.
  const ChaserCommand second = agent->act(observation);
  const std::vector<float> a2 = learner.actions(window.data(), 1, a.data());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(second.u_B[i], a2[i] * context.chaser.max_speed_mps, 1e-5) << i;

  // A checkpoint restores into a fresh learner of the same actor, and acts the same.
  Rtd3Learner resumed(spec, bandit_config(), 99);
  EXPECT_EQ(resumed.load_checkpoint(dir / "checkpoint.avtrtd3").at("episode"), 1);
  const std::vector<float> b = resumed.actions(window.data(), 1);
  for (int i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(a[i], b[i]);

  // The other learner's files, either way round, are InputErrors naming the file.
  DqnLearner dqn(NetworkSpec{}, LearnerConfig{}, 1);
  dqn.save_model(dir / "model.avtdqn", {{"episodes", 1}});
  EXPECT_THROW(make_agent("rtd3:" + (dir / "model.avtdqn").string()), InputError);
  EXPECT_THROW(make_agent("dqn:" + (dir / "model.avtrtd3").string()), InputError);
  ActorSpec other = spec;
  other.window = 3;
  Rtd3Learner mismatched(other, bandit_config(), 1);
  EXPECT_THROW(mismatched.load_checkpoint(dir / "checkpoint.avtrtd3"), InputError);
}

}  // namespace
}  // namespace avt
