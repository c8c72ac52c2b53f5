#pragma once
// Physics-only stepping of one episode for engine tests: reset_physics, then step_physics
// with a command (no render per step).
#include <cmath>
#include <memory>

#include "engine/env/step.h"

namespace avt::testing {

struct PhysicsRun {
  std::shared_ptr<const CompiledWorld> world;
  std::unique_ptr<StepScratch> scratch;
  EpisodeState state;

  explicit PhysicsRun(const SceneSpec& scene)
      : world(CompiledWorld::compile(scene)), scratch(std::make_unique<StepScratch>(*world)) {
    reset_physics(*world, state, *scratch, 1);
  }
  void run(double duration_s, const ChaserCommand& command = {}) {
    const int steps = static_cast<int>(std::lround(duration_s / world->constants().control_period_s));
    for (int i = 0; i < steps; ++i) step_physics(*world, state, *scratch, command);
  }
  BodyState target() const { return scratch->physics.target_state(0); }
  BodyState chaser() const { return scratch->physics.chaser_state(); }
};

}  // namespace avt::testing
