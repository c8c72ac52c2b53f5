// The augmentations of replayed states: the photometric jitter against what it promises (one
// exposure per state on colour only, noise of the stated std, values kept in [0, 1]) and the
// random shift against a pure translation.
#include "agents/dqn/state_augmentation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace avt {
namespace {

NetworkSpec rgbd_spec(int side) {
  NetworkSpec spec;
  spec.input = QInput::Rgbd;
  spec.history = 4;
  spec.resolution_px = side;
  return spec;
}

TEST(StateAugmentation, JitterScalesEachStatesColourByOneFactorAndLeavesDepthAlone) {
  torch::manual_seed(7);
  const NetworkSpec spec = rgbd_spec(8);
  const torch::Tensor states = torch::rand({16, spec.input_channels(), 8, 8}) * 0.5 + 0.1;  // no clipping at 1.3x
  const torch::Tensor out = photometric_jitter(states, spec, 0.3, 0.0);
  std::vector<double> factors;
  for (int c = 0; c < spec.input_channels(); ++c) {
    const bool depth = c % 4 == 3;
    const torch::Tensor ratio = out.select(1, c) / states.select(1, c);  // 16 x 8 x 8
    for (int i = 0; i < 16; ++i) {
      const double lo = ratio[i].min().item<double>(), hi = ratio[i].max().item<double>();
      EXPECT_NEAR(lo, hi, 1e-5) << "state " << i << " channel " << c;  // one factor over the image
      if (depth) EXPECT_NEAR(lo, 1.0, 1e-6) << "depth channel " << c << " changed";
      else if (c == 0) factors.push_back(lo);
      else EXPECT_NEAR(lo, factors[static_cast<std::size_t>(i)], 1e-5) << "state " << i << " channel " << c;
    }
  }
  // The factors spread over U(0.7, 1.3), not one draw for the batch.
  const auto [lo, hi] = std::minmax_element(factors.begin(), factors.end());
  EXPECT_GE(*lo, 0.7 - 1e-6);
  EXPECT_LE(*hi, 1.3 + 1e-6);
  EXPECT_GT(*hi - *lo, 0.2);
}

TEST(StateAugmentation, JitterNoiseHasTheStatedStdOnColourAndStaysInRange) {
  torch::manual_seed(11);
  const NetworkSpec spec = rgbd_spec(32);
  const torch::Tensor states = torch::full({32, spec.input_channels(), 32, 32}, 0.5f);
  const torch::Tensor diff = photometric_jitter(states, spec, 0.0, 0.05) - states;
  const torch::Tensor colour = diff.view({32, 4, 4, 32, 32}).narrow(2, 0, 3);
  const torch::Tensor depth = diff.view({32, 4, 4, 32, 32}).select(2, 3);
  EXPECT_NEAR(colour.std().item<double>(), 0.05, 0.05 * 0.02);
  EXPECT_NEAR(colour.mean().item<double>(), 0.0, 0.001);
  EXPECT_EQ(depth.abs().max().item<double>(), 0.0);
  // Near the ends of the range, noise and exposure are clamped, never out of [0, 1].
  const torch::Tensor bright = photometric_jitter(torch::full({8, spec.input_channels(), 32, 32}, 0.98f), spec, 0.5, 0.2);
  EXPECT_LE(bright.max().item<double>(), 1.0);
  EXPECT_GE(bright.min().item<double>(), 0.0);
}

TEST(StateAugmentation, ShiftTranslatesTheImageAndOffLeavesStatesAsTheyAre) {
  torch::manual_seed(3);
  const NetworkSpec spec = rgbd_spec(16);
  const torch::Tensor states = torch::rand({4, spec.input_channels(), 16, 16});
  EXPECT_TRUE(torch::equal(augment_states(states, spec, {}), states));
  const torch::Tensor shifted = random_shift(states, 2);
  ASSERT_EQ(shifted.sizes(), states.sizes());
  // Each output is the input moved by one (dy, dx) in [-2, 2]^2: its interior matches somewhere.
  for (int i = 0; i < 4; ++i) {
    bool found = false;
    for (int dy = -2; dy <= 2 && !found; ++dy)
      for (int dx = -2; dx <= 2 && !found; ++dx)
        found = torch::allclose(shifted[i].narrow(1, 2, 12).narrow(2, 2, 12),
                                states[i].narrow(1, 2 + dy, 12).narrow(2, 2 + dx, 12));
    EXPECT_TRUE(found) << "state " << i;
  }
}

}  // namespace
}  // namespace avt
