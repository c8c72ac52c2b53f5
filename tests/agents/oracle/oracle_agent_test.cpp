#include "agents/oracle/oracle_agent.h"

#include <gtest/gtest.h>

#include "tests/agents/agent_loop.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

const Eigen::Vector3d kRStar(0, 0, 5);

// Step response: the box held still at (0.5, -0.3, 7) m in C, the chaser starting at rest.
struct StepResponse {
  int settled_step = -1;     // steps, first step after which e stays < 0.1 m
  double final_error_m = 0;  // m, e at the last step
  double overshoot_m = 0;    // m, largest error component past r* (opposite to its start)
};

StepResponse step_response(ActuatorMode mode, int steps) {
  SceneSpec scene = testing::box_scene({0.5, -0.3, 7});
  scene.chaser.actuator = mode;
  Environment env(scene);
  OracleAgent oracle;
  const Eigen::Vector3d start_error = Eigen::Vector3d(0.5, -0.3, 7) - kRStar;
  StepResponse response;
  testing::run_agent(env, oracle, 0, steps, [&](const StepResult& r) {
    const Eigen::Vector3d error = r.info.p_C_T_m - kRStar;
    for (int axis = 0; axis < 3; ++axis)
      response.overshoot_m = std::max(response.overshoot_m, -error[axis] * (start_error[axis] > 0 ? 1 : -1));
    if (r.info.error_m >= 0.1)
      response.settled_step = -1;
    else if (response.settled_step < 0)
      response.settled_step = r.observation.step;
    response.final_error_m = r.info.error_m;
    return true;
  });
  return response;
}

TEST(OracleAgent, IsLabelledAsAnUpperBoundAndAsksForGroundTruth) {
  OracleAgent oracle;
  EXPECT_TRUE(oracle.needs_ground_truth());
  EXPECT_NE(oracle.name().find("oracle"), std::string::npos);
  EXPECT_NE(oracle.name().find("upper bound"), std::string::npos);
}

TEST(OracleAgent, ForceModeStepResponseSettlesOnRStarWithoutOvershoot) {
  const StepResponse r = step_response(ActuatorMode::Force, 300);
  std::cout << "force: settled at step " << r.settled_step << ", final e " << r.final_error_m << " m, overshoot "
            << r.overshoot_m << " m\n";
  // Settles within 15 s (measured: step 106; the bang-bang bound for 2.3 m at 50 N / 113.9 kg
  // is 4.6 s), so it then holds for the last half of the run.
  ASSERT_GE(r.settled_step, 0);
  EXPECT_LE(r.settled_step, 150);
  EXPECT_LT(r.final_error_m, 0.1);
  EXPECT_LT(r.overshoot_m, 0.1);
}

// The small integral term that removes the lag behind a drifting target overshoots a step
// slightly (measured 0.14 m from 2.3 m away); the stated bound is 0.2 m.
TEST(OracleAgent, VelocityModeStepResponseSettlesOnRStarWithSmallOvershoot) {
  const StepResponse r = step_response(ActuatorMode::Velocity, 300);
  std::cout << "velocity: settled at step " << r.settled_step << ", final e " << r.final_error_m << " m, overshoot "
            << r.overshoot_m << " m\n";
  // Settles within 15 s (measured: step 97), then holds for the last half of the run.
  ASSERT_GE(r.settled_step, 0);
  EXPECT_LE(r.settled_step, 150);
  EXPECT_LT(r.final_error_m, 0.1);
  EXPECT_LT(r.overshoot_m, 0.2);
}

TEST(OracleAgent, PositionModeStepsToWithinHalfAStep) {
  // Discrete 0.5 m steps: each axis ends within half a step of r*.
  SceneSpec scene = testing::box_scene({0.5, -0.3, 7});
  scene.chaser.actuator = ActuatorMode::Position;
  Environment env(scene);
  OracleAgent oracle;
  Eigen::Vector3d error = Eigen::Vector3d::Zero();
  testing::run_agent(env, oracle, 0, 30, [&](const StepResult& r) {
    error = r.info.p_C_T_m - kRStar;
    return true;
  });
  EXPECT_LE(error.cwiseAbs().maxCoeff(), 0.25 + 1e-6) << error.transpose();
}

TEST(OracleAgent, HoldsASlowlyDriftingTargetNearRStar) {
  // Starts at r*, drifts at (0.05, -0.03, 0.04) m/s: e stays under 0.2 m for 1000 steps.
  for (ActuatorMode mode : {ActuatorMode::Force, ActuatorMode::Velocity}) {
    SceneSpec scene = testing::box_scene(kRStar);
    scene.targets[0].initial.v_C_T_mps = {0.05, -0.03, 0.04};
    scene.chaser.actuator = mode;
    Environment env(scene);
    OracleAgent oracle;
    double worst_m = 0;
    const int steps = testing::run_agent(env, oracle, 0, 1000, [&](const StepResult& r) {
      worst_m = std::max(worst_m, r.info.error_m);
      return true;
    });
    std::cout << to_string(mode) << ": worst e " << worst_m << " m over " << steps << " steps\n";
    EXPECT_EQ(steps, 1000) << to_string(mode);
    EXPECT_LT(worst_m, 0.2) << to_string(mode);
  }
}

}  // namespace
}  // namespace avt
