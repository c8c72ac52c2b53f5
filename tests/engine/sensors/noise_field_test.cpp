#include "engine/sensors/noise_field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <opencv2/core/utility.hpp>

namespace avt {
namespace {

// The draws have the normal's moments and tail mass, and depend on the stream alone.
TEST(NoiseField, DrawsAreStandardNormal) {
  std::mt19937_64 rng(4);
  Image<float, 3> field(256, 256);
  fill_standard_normal(rng, field);
  double sum = 0, sum_sq = 0, sum_4 = 0;
  std::size_t beyond_2_sigma = 0;
  const std::size_t n = field.value_count();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = field.data()[i];
    sum += x;
    sum_sq += x * x;
    sum_4 += x * x * x * x;
    beyond_2_sigma += std::abs(x) > 2;
  }
  const double mean = sum / n, variance = sum_sq / n - mean * mean;
  EXPECT_NEAR(mean, 0, 0.01);
  EXPECT_NEAR(variance, 1, 0.01);
  EXPECT_NEAR(sum_4 / n, 3, 0.1);                                     // kurtosis of the normal
  EXPECT_NEAR(static_cast<double>(beyond_2_sigma) / n, 0.0455, 0.002);  // 2 (1 - Phi(2))
}

TEST(NoiseField, OneDrawOfTheStreamPerFieldAndTheSameStreamTheSameField) {
  std::mt19937_64 a(9), b(9);
  Image<float, 1> fa(37, 5), fb(37, 5);  // a row length that is no multiple of four
  fill_standard_normal(a, fa);
  fill_standard_normal(b, fb);
  for (std::size_t i = 0; i < fa.value_count(); ++i) ASSERT_EQ(fa.data()[i], fb.data()[i]) << i;
  EXPECT_EQ(a, b);
  std::mt19937_64 c(9);
  c.discard(1);
  EXPECT_EQ(a, c);
  fill_standard_normal(a, fa);
  EXPECT_NE(fa.data()[0], fb.data()[0]);  // the next field is a new draw
}

// FNV-1a over the values' bits.
template <int C>
std::uint64_t fnv1a(const Image<float, C>& field) {
  std::uint64_t h = 1469598103934665603ULL;
  for (std::size_t i = 0; i < field.value_count(); ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, &field.data()[i], sizeof bits);
    h = (h ^ bits) * 1099511628211ULL;
  }
  return h;
}

// The rows fill in parallel, each from its own start of the splitmix sequence: the values are
// those of the one pass in order that every committed result was drawn with (hashes of main's
// noise_field.cpp at 1544e61, before the rows were split), for any thread count.
TEST(NoiseField, ParallelRowsGiveTheFieldsOfOnePassInOrderForAnyThreadCount) {
  const int threads_before = cv::getNumThreads();
  for (const int threads : {1, 2, 3}) {
    cv::setNumThreads(threads);
    std::mt19937_64 a(9), b(4);
    Image<float, 1> odd(37, 5);
    Image<float, 3> frame(256, 256);
    fill_standard_normal(a, odd);
    fill_standard_normal(b, frame);
    EXPECT_EQ(fnv1a(odd), 13642172027728385370ULL) << threads << " threads";
    EXPECT_EQ(fnv1a(frame), 11899637423321371736ULL) << threads << " threads";
  }
  cv::setNumThreads(threads_before);
}

}  // namespace
}  // namespace avt
