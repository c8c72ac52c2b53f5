#include "engine/sensors/sensor_state.h"

namespace avt {

namespace {
double draw_uniform(std::mt19937_64& rng, double min, double max) {
  return std::uniform_real_distribution<double>(min, max)(rng);
}
}  // namespace

void reset_sensor_state(const SensorsSpec& spec, std::uint64_t sensor_seed, SensorState& state) {
  state.rng.seed(sensor_seed);
  state.gain = spec.camera.gain;
  state.read_noise_levels = spec.camera.read_noise_levels;
  state.electrons_per_level = spec.camera.electrons_per_level;
  state.depth_k_per_m = spec.depth.noise_k_per_m;
  const SensorRandomiseSpec& r = spec.randomise;
  if (!r.enabled) return;
  // Evaluated one statement at a time: the draw order is part of the seed's meaning.
  state.gain = draw_uniform(state.rng, r.gain_min, r.gain_max);
  state.read_noise_levels = draw_uniform(state.rng, r.read_noise_min_levels, r.read_noise_max_levels);
  state.electrons_per_level = draw_uniform(state.rng, r.electrons_per_level_min, r.electrons_per_level_max);
  state.depth_k_per_m = draw_uniform(state.rng, r.depth_k_min_per_m, r.depth_k_max_per_m);
}

}  // namespace avt
