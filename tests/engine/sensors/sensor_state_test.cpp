#include "engine/sensors/sensor_state.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

namespace avt {
namespace {

TEST(SensorState, WithoutRandomisationTheEpisodeTakesTheScenesValues) {
  SensorsSpec spec;
  spec.camera.gain = 1.7;
  spec.camera.read_noise_levels = 2.5;
  spec.camera.electrons_per_level = 33;
  spec.depth.noise_k_per_m = 0.004;
  SensorState state;
  reset_sensor_state(spec, 5, state);
  EXPECT_EQ(state.gain, 1.7);
  EXPECT_EQ(state.read_noise_levels, 2.5);
  EXPECT_EQ(state.electrons_per_level, 33);
  EXPECT_EQ(state.depth_k_per_m, 0.004);
}

TEST(SensorState, RandomisationDrawsEachValueInItsRangeFromTheSeed) {
  SensorsSpec spec;
  spec.randomise.enabled = true;
  const SensorRandomiseSpec& r = spec.randomise;
  std::vector<double> gains;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    SensorState state;
    reset_sensor_state(spec, seed, state);
    const std::array<std::array<double, 3>, 4> drawn = {{
        {state.gain, r.gain_min, r.gain_max},
        {state.read_noise_levels, r.read_noise_min_levels, r.read_noise_max_levels},
        {state.electrons_per_level, r.electrons_per_level_min, r.electrons_per_level_max},
        {state.depth_k_per_m, r.depth_k_min_per_m, r.depth_k_max_per_m},
    }};
    for (const auto& [value, min, max] : drawn) {
      EXPECT_GE(value, min) << seed;
      EXPECT_LE(value, max) << seed;
    }
    gains.push_back(state.gain);
  }
  // Spread over the range, not stuck at one value.
  EXPECT_LT(*std::min_element(gains.begin(), gains.end()), r.gain_min + 0.1 * (r.gain_max - r.gain_min));
  EXPECT_GT(*std::max_element(gains.begin(), gains.end()), r.gain_max - 0.1 * (r.gain_max - r.gain_min));
  // The same seed draws the same values.
  SensorState a, b;
  reset_sensor_state(spec, 77, a);
  reset_sensor_state(spec, 77, b);
  EXPECT_EQ(a.gain, b.gain);
  EXPECT_EQ(a.depth_k_per_m, b.depth_k_per_m);
  EXPECT_EQ(a.rng, b.rng);
}

}  // namespace
}  // namespace avt
