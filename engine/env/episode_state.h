#pragma once
// Tier 3 of the environment (spec -> compiled world -> episode state): everything that
// changes during an episode, as a plain value. Copying one is a snapshot; giving it back to
// Environment::restore continues bit-identically (engine/env/environment.h).
#include <random>

#include "engine/env/chaser_command.h"
#include "engine/env/perturbation.h"
#include "engine/env/reward.h"
#include "engine/physics/world.h"

namespace avt {

struct EpisodeState {
  PhysicsState physics;        // chaser and targets, exactly as Bullet holds them
  std::mt19937_64 rng;         // the episode's only generator (initial state, perturbations)
  DelayedEnding ending;        // consecutive lost steps
  FrameBlur<Image8u3> rgb_blur;         // blur history of the camera colour (deep copies)
  FrameBlur<Image32f1> depth_blur;       // blur history of the camera depth
  int step = 0;                // steps since reset
  double time_s = 0;           // s of simulated time since reset
  ChaserCommand last_command;  // the command of the last step (a delayed step runs it longer)
  double noise_factor = 1;     // unitless, actuator factor drawn in the last step
  double delay_s = 0;          // s, extra period drawn in the last step
  bool collision = false;      // the chaser touched a target in the last step
  Eigen::Vector3d push_I_N = Eigen::Vector3d::Zero();  // N in I, the user's push on the tracked target in the last step
};

}  // namespace avt
