#pragma once
// The sensors' part of an episode state: their own random stream and this episode's values
// (drawn at reset when the scene randomises them), plus the auto-exposure gain that evolves
// from frame to frame. A plain value: copying an EpisodeState copies it, so a snapshot
// reproduces the same noisy frames.
#include <cstdint>
#include <random>

#include "engine/scene/scene_spec.h"

namespace avt {

struct SensorState {
  std::mt19937_64 rng;              // the episode's sensor stream, apart from the actuator's draws
  double gain = 1;                  // unitless, the camera's exposure gain now (auto: moves every frame)
  double read_noise_levels = 0;     // levels, this episode's read-noise sigma
  double electrons_per_level = 1;   // e-/level, this episode's shot-noise scale
  double depth_k_per_m = 0;         // 1/m, this episode's k of the depth noise sigma0 + k z^2
};

// Seeds the stream with `sensor_seed` (engine/env/episode_seeds.h) and takes this episode's
// values from the scene, or draws them from the stream when sensors.randomise is on: always
// all four, in a fixed order, so which models are on changes no draw.
void reset_sensor_state(const SensorsSpec& spec, std::uint64_t sensor_seed, SensorState& state);

}  // namespace avt
