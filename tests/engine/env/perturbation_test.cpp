#include "engine/env/perturbation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace avt {
namespace {

TEST(Perturbation, NoiseFactorIsNormalOneAndPointThree) {
  PerturbationSpec spec;
  spec.actuator_noise = true;
  std::mt19937_64 rng(5);
  const int n = 40000;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double f = draw_perturbation(spec, rng).noise_factor;
    sum += f;
    sum_sq += f * f;
  }
  const double mean = sum / n, std = std::sqrt(sum_sq / n - mean * mean);
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(std, 0.3, 0.005);
}

TEST(Perturbation, DelayIsUniformUpToHalfASecond) {
  PerturbationSpec spec;
  spec.time_delay = true;
  std::mt19937_64 rng(6);
  const int n = 40000;
  double sum = 0, sum_sq = 0, lo = 1, hi = 0;
  for (int i = 0; i < n; ++i) {
    const double d = draw_perturbation(spec, rng).delay_s;
    sum += d;
    sum_sq += d * d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  const double mean = sum / n, var = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0.25, 0.005);
  EXPECT_NEAR(var, 0.25 / 12.0, 0.001);  // U(0, 0.5): variance 0.5^2 / 12
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 0.5);
  EXPECT_LT(lo, 0.01);
  EXPECT_GT(hi, 0.49);
}

TEST(Perturbation, OffMeansNeutralAndDrawsNothing) {
  std::mt19937_64 a(7), b(7);
  const PerturbationDraw d = draw_perturbation(PerturbationSpec{}, a);
  EXPECT_EQ(d.noise_factor, 1.0);
  EXPECT_EQ(d.delay_s, 0.0);
  EXPECT_EQ(a(), b());  // the episode's stream is untouched
}

TEST(FrameBlur, OutputIsTheMeanOfTheLastNFrames) {
  FrameBlur<Image8u3> blur(2);  // N = 3
  const auto frame = [](int value) {
    Image8u3 f(4, 4);
    std::fill(f.data(), f.data() + f.value_count(), static_cast<std::uint8_t>(value));
    return f;
  };
  Image8u3 out;
  blur.reset(frame(30));
  blur.push(frame(30), out);
  EXPECT_EQ(out.at(0, 0, 0), 30);
  blur.push(frame(60), out);
  EXPECT_EQ(out.at(0, 0, 0), 40);   // (30 + 30 + 60) / 3
  blur.push(frame(90), out);
  EXPECT_EQ(out.at(1, 2, 2), 60);   // (30 + 60 + 90) / 3
  blur.push(frame(120), out);
  EXPECT_EQ(out.at(3, 3, 1), 90);   // (60 + 90 + 120) / 3
}

TEST(FrameBlur, DepthIsAveragedInFloatAndCopiesOwnTheirHistory) {
  FrameBlur<Image32f1> blur(1);  // N = 2
  const auto frame = [](float value) {
    Image32f1 f(3, 2);
    std::fill(f.data(), f.data() + f.value_count(), value);
    return f;
  };
  Image32f1 out;
  blur.reset(frame(4.0f));
  blur.push(frame(5.0f), out);
  EXPECT_FLOAT_EQ(out.at(1, 2), 4.5f);
  // A copy (an episode snapshot) goes on from the same history, unaffected by the original.
  FrameBlur<Image32f1> copy = blur;
  blur.push(frame(100.0f), out);
  Image32f1 copy_out;
  copy.push(frame(7.0f), copy_out);
  EXPECT_FLOAT_EQ(copy_out.at(0, 0), 6.0f);  // (5 + 7) / 2
  EXPECT_FLOAT_EQ(out.at(0, 0), 52.5f);      // (5 + 100) / 2
}

}  // namespace
}  // namespace avt
