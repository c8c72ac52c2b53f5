#pragma once
// Tier 3 of the environment (spec -> compiled world -> episode state): everything that
// changes during an episode, as a plain value and nothing else (no spec, no cache). Copying
// one is a snapshot; stepping a copy, in any StepScratch of the same compiled world, continues
// bit-identically (engine/env/step.h).
#include <cstdint>
#include <random>
#include <vector>

#include "engine/env/camera_frame.h"
#include "engine/env/chaser_command.h"
#include "engine/env/episode_lighting.h"
#include "engine/env/perturbation.h"
#include "engine/physics/physics_world.h"
#include "engine/sensors/sensor_state.h"

namespace avt {

struct EpisodeState {
  PhysicsState physics;        // chaser and targets, exactly as Bullet holds them
  std::mt19937_64 rng;         // the episode's generator (initial state, perturbations)
  SensorState sensors;         // the sensor models' own stream, drawn values and exposure gain
  int lost_steps = 0;          // steps, consecutive lost count of the delayed ending
  FrameBlur<Image8u3> rgb_blur;    // blur history of the camera colour (deep copies)
  FrameBlur<Image32f1> depth_blur; // blur history of the camera depth
  CameraFrame frame;           // the camera's images of this moment (deep copies)
  int step = 0;                // steps since reset
  double time_s = 0;           // s of simulated time since reset
  ChaserCommand last_command;  // the command of the last step (a delayed step runs it longer)
  double noise_factor = 1;     // unitless, actuator factor drawn in the last step
  double delay_s = 0;          // s, extra period drawn in the last step
  bool collision = false;      // the chaser touched a target in the last step
  double delta_v_mps = 0;      // m/s, the chaser's delta-v spent since reset (PhysicsWorld::advance)
  double step_delta_v_mps = 0; // m/s, the part of it spent in the last step (the reward's fuel term)
  Eigen::Vector3d push_I_N = Eigen::Vector3d::Zero();  // N in I, the user's push on the tracked target in the last step
  std::vector<Eigen::Vector3d> pending_push_I_N;       // N in I per target, for the next step only
  // Which moment this is: a new value at every reset, step and placement, so that a scratch
  // knows whether its Bullet world already holds `physics` (engine/env/step_scratch.h).
  std::uint64_t moment = 0;
  EpisodeLighting lighting;    // this episode's sun and Earth (scenes with a `lighting` block)
  // What the reset drew the sky from, so a live change of the sky (change_sky) draws it again.
  std::uint64_t seed = 0;                                 // the reset's seed
  Eigen::Vector3d p_I_target0_m = Eigen::Vector3d::Zero();  // m, the tracked target at reset, in I
};

}  // namespace avt
