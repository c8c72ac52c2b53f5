#include "agents/manual/manual_agent.h"

#include <gtest/gtest.h>

#include <set>

#include "engine/env/action_set.h"
#include "engine/io/input_error.h"

namespace avt {
namespace {

const Observation kFrame{};

ManualAgent ready_agent(ActuatorMode mode = ActuatorMode::Force) {
  AgentContext context;
  context.chaser.actuator = mode;
  ManualAgent agent;
  agent.reset(context);
  return agent;
}

TEST(ManualAgent, NothingHeldGivesActionZero) {
  ManualAgent agent = ready_agent();
  const ChaserCommand command = agent.act(kFrame);
  EXPECT_EQ(command.action, 0);
  EXPECT_EQ(command.u_B, Eigen::Vector3d::Zero());
}

TEST(ManualAgent, HeldKeyRepeatsItsActionEveryStepUntilReleased) {
  // Force mode: a held W is continuous full forward thrust.
  ManualAgent agent = ready_agent();
  agent.press(ManualKey::W);
  for (int step = 0; step < 5; ++step) {
    const ChaserCommand command = agent.act(kFrame);
    EXPECT_EQ(command.action, 5);
    EXPECT_EQ(command.u_B, Eigen::Vector3d(0, 0, 50));
  }
  agent.release(ManualKey::W);
  EXPECT_EQ(agent.act(kFrame).action, 0);
}

TEST(ManualAgent, KeysMapToTheDocumentedDirections) {
  const std::pair<ManualKey, Eigen::Vector3d> expected[] = {
      {ManualKey::W, {0, 0, 1}},  {ManualKey::S, {0, 0, -1}}, {ManualKey::D, {1, 0, 0}}, {ManualKey::A, {-1, 0, 0}},
      {ManualKey::F, {0, 1, 0}},  {ManualKey::R, {0, -1, 0}}, {ManualKey::C, {1, 1, 0}}, {ManualKey::Z, {-1, 1, 0}},
      {ManualKey::E, {1, -1, 0}}, {ManualKey::Q, {-1, -1, 0}}};
  std::set<int> actions;
  for (const auto& [key, direction] : expected) {
    const int action = action_for_key(key);
    EXPECT_EQ(action_directions()[action], direction) << "action " << action;
    actions.insert(action);
  }
  EXPECT_EQ(actions.size(), 10u);  // every non-zero action has exactly one key
}

TEST(ManualAgent, LastPressedKeyWinsAndReleasingItFallsBack) {
  ManualAgent agent = ready_agent();
  agent.press(ManualKey::A);
  agent.press(ManualKey::W);
  EXPECT_EQ(agent.act(kFrame).action, 5);
  agent.release(ManualKey::W);
  EXPECT_EQ(agent.act(kFrame).action, 2);
  agent.press(ManualKey::A);  // auto-repeat of a held key changes nothing
  agent.release(ManualKey::A);
  EXPECT_EQ(agent.act(kFrame).action, 0);
}

TEST(ManualAgent, HeldButtonActsLikeAKeyInVelocityMode) {
  ManualAgent agent = ready_agent(ActuatorMode::Velocity);
  agent.set_held_action(9);
  EXPECT_EQ(agent.act(kFrame).u_B, Eigen::Vector3d(5, -5, 0));
  EXPECT_EQ(agent.act(kFrame).action, 9);
  agent.press(ManualKey::S);  // a key overrides the button while held
  EXPECT_EQ(agent.act(kFrame).action, 6);
  agent.release(ManualKey::S);
  EXPECT_EQ(agent.act(kFrame).action, 9);
  agent.set_held_action(0);
  EXPECT_EQ(agent.act(kFrame).action, 0);
  EXPECT_THROW(agent.set_held_action(11), InputError);
  EXPECT_THROW(agent.set_held_action(-1), InputError);
}

TEST(ManualAgent, ResetReleasesEverything) {
  ManualAgent agent = ready_agent();
  agent.press(ManualKey::D);
  agent.set_held_action(3);
  agent.reset(AgentContext{});
  EXPECT_EQ(agent.act(kFrame).action, 0);
}

}  // namespace
}  // namespace avt
