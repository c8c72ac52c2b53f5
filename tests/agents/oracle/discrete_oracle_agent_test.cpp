#include "agents/oracle/discrete_oracle_agent.h"

#include <gtest/gtest.h>

#include "agents/registry.h"
#include "engine/env/action_set.h"
#include "tests/agents/agent_loop.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

// Ground truth with the target at p_C_T moving at v_I (chaser at rest, axes aligned with I).
StepInfo truth_at(const Eigen::Vector3d& p_C_T, const Eigen::Vector3d& v_I = Eigen::Vector3d::Zero()) {
  StepInfo info;
  info.p_C_T_m = p_C_T;
  info.targets.resize(1);
  info.targets[0].v_I_mps = v_I;
  return info;
}

int chosen_action(ActuatorMode mode, const StepInfo& truth) {
  DiscreteOracleAgent oracle;
  SceneSpec scene = testing::box_scene({0, 0, 5});
  scene.chaser.actuator = mode;
  AgentContext context;
  context.chaser = scene.chaser;
  oracle.reset(context);
  oracle.observe_ground_truth(truth);
  return oracle.act(Observation{}).action;
}

TEST(DiscreteOracle, IsLabelledAsAnUpperBoundAndComesFromTheRegistry) {
  const std::unique_ptr<Agent> agent = make_agent("oracle:discrete");
  EXPECT_TRUE(agent->needs_ground_truth());
  EXPECT_NE(agent->name().find("upper bound"), std::string::npos);
}

TEST(DiscreteOracle, TakesTheStepThatLandsTheTargetOnRStar) {
  // One 0.5 m position step along +x, -y, +z or a diagonal brings the target exactly to r*.
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({0.5, 0, 5})), 1);
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({0, -0.5, 5})), 4);
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({0, 0, 5.5})), 5);
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({-0.5, -0.5, 5})), 10);
  // Velocity mode: 5 m/s for 0.1 s is the same 0.5 m.
  EXPECT_EQ(chosen_action(ActuatorMode::Velocity, truth_at({0, 0.5, 5})), 3);
}

TEST(DiscreteOracle, HoldsWhenTheTargetDriftsLessThanHalfAStep) {
  // At r*, drifting 0.1 m per period: holding leaves 0.1 m, any step at least 0.4 m.
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({0, 0, 5}, {1.0, 0, 0})), 0);
  // Drifting 0.4 m per period along +x: following it leaves 0.1 m.
  EXPECT_EQ(chosen_action(ActuatorMode::Position, truth_at({0, 0, 5}, {4.0, 0, 0})), 1);
}

TEST(DiscreteOracle, ForceModeAccountsForTheChasersOwnVelocity) {
  // The chaser already closes at 1 m/s along +z and the target sits at r*: braking (-z) is best.
  StepInfo truth = truth_at({0, 0, 5});
  truth.chaser.v_I_mps = {0, 0, 1.0};
  EXPECT_EQ(chosen_action(ActuatorMode::Force, truth), 6);
}

TEST(DiscreteOracle, KeepsAStillTargetAtRStarForAWholeEpisode) {
  // Closed loop in the environment: the target starts 2 m off r* and stays within one step.
  SceneSpec scene = testing::box_scene({1.0, -0.5, 6.5});
  scene.chaser.actuator = ActuatorMode::Position;
  Environment env(scene);
  DiscreteOracleAgent oracle;
  double last_error_m = 1e9;
  const int steps = testing::run_agent(env, oracle, 0, 200, [&](const StepResult& r) {
    last_error_m = r.info.error_m;
    return true;
  });
  EXPECT_EQ(steps, 200);
  EXPECT_LT(last_error_m, 0.5 * std::sqrt(2.0));
}

}  // namespace
}  // namespace avt
