#include "engine/sensors/camera_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "engine/image/cv_image.h"

namespace avt {
namespace {

constexpr int kSize = 256;  // px, the default camera's frame

// A flat field of one rendered level.
Image8u3 flat_field(int level) {
  Image8u3 image(kSize, kSize);
  cv_view(image).setTo(cv::Scalar::all(level));
  return image;
}

// A camera model with every effect off: tests switch on the one they measure.
CameraSensorSpec quiet_camera() {
  CameraSensorSpec spec;
  spec.enabled = true;
  spec.shot_noise = false;
  spec.read_noise_levels = 0;
  spec.bloom_fraction = 0;
  return spec;
}

SensorState state_for(const CameraSensorSpec& spec, std::uint64_t seed = 1) {
  SensorsSpec sensors;
  sensors.camera = spec;
  SensorState state;
  reset_sensor_state(sensors, seed, state);
  return state;
}

// Mean and variance over every value of one read-out.
std::pair<double, double> moments(const Image8u3& image) {
  cv::Scalar mean, stddev;
  cv::meanStdDev(cv_view(image).reshape(1), mean, stddev);
  return {mean[0], stddev[0] * stddev[0]};
}

Image8u3 read_out(const CameraSensorSpec& spec, SensorState& state, const Image8u3& rendered, double dt_s = 0.1) {
  CameraModelScratch scratch;
  Image8u3 out;
  apply_camera_model(spec, state, dt_s, rendered, out, scratch);
  return out;
}

TEST(CameraModel, ReadNoiseSigmaOnAFlatGreyFieldMatchesTheModel) {
  CameraSensorSpec spec = quiet_camera();
  spec.read_noise_levels = 3.0;
  SensorState state = state_for(spec);
  const auto [mean, variance] = moments(read_out(spec, state, flat_field(100)));
  EXPECT_NEAR(mean, 100, 0.05);
  // Rounding to 8 bits adds 1/12 level^2 to the read noise's variance.
  EXPECT_NEAR(std::sqrt(variance), 3.0, 0.3);
  EXPECT_NEAR(variance, 9 + 1.0 / 12, 0.05 * 9);
}

TEST(CameraModel, ShotNoiseVarianceGrowsWithTheLevelAsLevelOverElectronsPerLevel) {
  CameraSensorSpec spec = quiet_camera();
  spec.shot_noise = true;
  spec.electrons_per_level = 4;
  SensorState state = state_for(spec);
  for (const int level : {20, 60, 120, 200}) {
    const auto [mean, variance] = moments(read_out(spec, state, flat_field(level)));
    const double expected = level / spec.electrons_per_level + 1.0 / 12;
    EXPECT_NEAR(mean, level, 0.05) << level;
    EXPECT_NEAR(variance, expected, 0.1 * expected) << level;
  }
}

// Background 25 x gain 4 = 100 levels; a 4-row block rendered 200 reads 800, 545 above the
// full well of 255. Half of it (bloom_fraction) spills, half of that each way: 4 x 136.25 =
// 545 levels per column and direction, and each neighbour holds 155 more: three rows filled
// to 255, the fourth at 100 + 80 = 180, the fifth untouched.
TEST(CameraModel, ASaturatedRegionClipsTo255AndBloomsAlongTheColumnByTheModelledExtent) {
  CameraSensorSpec spec = quiet_camera();
  spec.gain = 4;
  spec.bloom_fraction = 0.5;
  Image8u3 rendered = flat_field(25);
  const cv::Rect block(100, 100, 20, 4);
  cv_view(rendered)(block).setTo(cv::Scalar::all(200));
  SensorState state = state_for(spec);
  const Image8u3 out = read_out(spec, state, rendered);
  for (int c = 0; c < 3; ++c) {
    const int x = 110;
    for (int y = block.y; y < block.y + block.height; ++y) EXPECT_EQ(out.at(y, x, c), 255) << y;
    for (int d = 1; d <= 3; ++d) {
      EXPECT_EQ(out.at(block.y - d, x, c), 255) << "above " << d;
      EXPECT_EQ(out.at(block.y + block.height - 1 + d, x, c), 255) << "below " << d;
    }
    EXPECT_EQ(out.at(block.y - 4, x, c), 180);
    EXPECT_EQ(out.at(block.y + block.height + 3, x, c), 180);
    EXPECT_EQ(out.at(block.y - 5, x, c), 100);
    EXPECT_EQ(out.at(block.y + block.height + 4, x, c), 100);
    // Along the column only: the neighbouring columns keep the background.
    EXPECT_EQ(out.at(block.y, block.x - 1, c), 100);
    EXPECT_EQ(out.at(block.y, block.x + block.width, c), 100);
  }
  // Without blooming the block clips and nothing spills.
  spec.bloom_fraction = 0;
  const Image8u3 clipped = read_out(spec, state, rendered);
  EXPECT_EQ(clipped.at(block.y, 110, 0), 255);
  EXPECT_EQ(clipped.at(block.y - 1, 110, 0), 100);
}

TEST(CameraModel, AFixedGainScalesTheLevelUpToTheSaturationLevel) {
  CameraSensorSpec spec = quiet_camera();
  spec.gain = 2.5;
  SensorState state = state_for(spec);
  EXPECT_EQ(read_out(spec, state, flat_field(40)).at(10, 10, 1), 100);
  spec.saturation_level = 180;  // a full well below the 8-bit top clips there
  EXPECT_EQ(read_out(spec, state, flat_field(230)).at(0, 0, 0), 180);
}

// Rendered level 20, target 120, tau 1 s, 0.1 s frames: the level follows
// 120 - 100 exp(-t / tau), so it crosses 20 + 0.632 x 100 at t = tau.
TEST(CameraModel, AutoExposureReachesItsTargetWithTheConfiguredTimeConstant) {
  CameraSensorSpec spec = quiet_camera();
  spec.exposure = ExposureMode::Auto;
  spec.gain = 1;
  spec.target_level = 120;
  spec.time_constant_s = 1.0;
  SensorState state = state_for(spec);
  const Image8u3 rendered = flat_field(20);
  const double dt_s = 0.1;
  std::vector<double> levels = {moments(read_out(spec, state, rendered, 0.0)).first};  // first frame holds
  EXPECT_NEAR(levels[0], 20, 1e-9);
  for (int n = 1; n <= 80; ++n) levels.push_back(moments(read_out(spec, state, rendered, dt_s)).first);
  const double level_63 = 20 + (1 - std::exp(-1.0)) * 100;
  double t_63 = -1;
  for (std::size_t n = 1; n < levels.size() && t_63 < 0; ++n)
    if (levels[n] >= level_63) t_63 = dt_s * ((n - 1) + (level_63 - levels[n - 1]) / (levels[n] - levels[n - 1]));
  EXPECT_NEAR(t_63, spec.time_constant_s, 0.1 * spec.time_constant_s);
  EXPECT_NEAR(levels.back(), 120, 1.0);  // after 8 tau
}

TEST(CameraModel, AutoGainStaysWithinItsBoundsAndHoldsOnABlackFrame) {
  CameraSensorSpec spec = quiet_camera();
  spec.exposure = ExposureMode::Auto;
  spec.max_gain = 3;
  EXPECT_DOUBLE_EQ(next_auto_gain(spec, 2.0, 0.0, 0.1), 2.0);
  double gain = 1;
  for (int n = 0; n < 200; ++n) gain = next_auto_gain(spec, gain, 1.0, 0.1);  // wants 110
  EXPECT_NEAR(gain, 3.0, 1e-6);
}

TEST(CameraModel, TheSameStreamGivesTheSameFrameAndAnotherSeedAnother) {
  CameraSensorSpec spec;  // the defaults: shot and read noise on
  SensorState a = state_for(spec, 9), b = state_for(spec, 9), c = state_for(spec, 10);
  const Image8u3 rendered = flat_field(90);
  const Image8u3 fa = read_out(spec, a, rendered), fb = read_out(spec, b, rendered), fc = read_out(spec, c, rendered);
  EXPECT_EQ(cv::norm(cv_view(fa), cv_view(fb), cv::NORM_INF), 0);
  EXPECT_GT(cv::norm(cv_view(fa), cv_view(fc), cv::NORM_INF), 0);
  // The next frame of one stream is a new draw.
  const Image8u3 next = read_out(spec, a, rendered);
  EXPECT_GT(cv::norm(cv_view(fa), cv_view(next), cv::NORM_INF), 0);
}

}  // namespace
}  // namespace avt
