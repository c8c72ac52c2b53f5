// The read-back's vectorised depth conversion against the scalar formula it replaced, bit for
// bit: every window depth in [0, 1] at the default clips, and a stride through them at others.
#include "engine/render/depth_conversion.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

namespace avt {
namespace {

// The formula as the read-back wrote it before, one pixel at a time (this file is built with
// the default floating-point flags).
float scalar_metric_depth(float d, float n, float f) {
  return d >= 1.0f ? 0.0f : 2.0f * f * n / ((f + n) - (2.0f * d - 1.0f) * (f - n));
}

// Window depths from bit pattern 0 (d = 0) to that of 1.0f, every `stride`-th one.
std::int64_t count_differences(float n, float f, std::uint32_t stride) {
  constexpr int kChunk = 1 << 16;
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  std::vector<float> window(kChunk), metric(kChunk);
  std::int64_t differences = 0;
  for (std::uint64_t bits = 0; bits <= one;) {
    int count = 0;
    for (; count < kChunk && bits <= one; ++count, bits += stride)
      window[count] = std::bit_cast<float>(static_cast<std::uint32_t>(bits));
    window_to_metric_depth(window.data(), metric.data(), count, n, f);
    for (int i = 0; i < count; ++i)
      differences += std::bit_cast<std::uint32_t>(metric[i]) !=
                     std::bit_cast<std::uint32_t>(scalar_metric_depth(window[i], n, f));
  }
  return differences;
}

TEST(DepthConversion, EveryWindowDepthGivesTheBitsOfTheScalarFormula) {
  EXPECT_EQ(count_differences(0.1f, 20.0f, 1), 0);  // the default camera's clips
  EXPECT_EQ(count_differences(0.05f, 30.0f, 97), 0);
  EXPECT_EQ(count_differences(0.01f, 100.0f, 101), 0);
}

TEST(DepthConversion, NearPlaneFarPlaneAndSky) {
  const float window[] = {0.0f, 1.0f, 0.5f};
  float metric[3];
  window_to_metric_depth(window, metric, 3, 0.1f, 20.0f);
  EXPECT_FLOAT_EQ(metric[0], 0.1f);  // d = 0 is the near plane
  EXPECT_EQ(metric[1], 0.0f);        // d = 1 is the sky
  EXPECT_NEAR(metric[2], 2 * 20.0 * 0.1 / 20.1, 1e-6);  // d = 0.5: 2fn / (f + n)
}

}  // namespace
}  // namespace avt
