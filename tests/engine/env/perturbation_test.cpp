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
  FrameBlur blur(2);  // N = 3
  const auto frame = [](int value) { return cv::Mat(4, 4, CV_8UC3, cv::Scalar::all(value)); };
  cv::Mat out;
  blur.reset(frame(30));
  blur.push(frame(30), out);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0)[0], 30);
  blur.push(frame(60), out);
  EXPECT_EQ(out.at<cv::Vec3b>(0, 0)[0], 40);   // (30 + 30 + 60) / 3
  blur.push(frame(90), out);
  EXPECT_EQ(out.at<cv::Vec3b>(1, 2)[2], 60);   // (30 + 60 + 90) / 3
  blur.push(frame(120), out);
  EXPECT_EQ(out.at<cv::Vec3b>(3, 3)[1], 90);   // (60 + 90 + 120) / 3
}

}  // namespace
}  // namespace avt
