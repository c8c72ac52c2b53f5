#include "engine/sensors/noise_field.h"

#include <array>
#include <cmath>
#include <cstdint>

#include "engine/sensors/row_stripes.h"

namespace avt {

namespace {

constexpr int kQuantileBits = 16;
constexpr std::size_t kQuantiles = std::size_t(1) << kQuantileBits;

// x with Phi(x) = p, by bisection on erfc to 18 / 2^32 (well below a float's step at these
// magnitudes); the table is built once per process.
double normal_quantile(double p) {
  double lo = -9, hi = 9;
  for (int i = 0; i < 32; ++i) {
    const double mid = (lo + hi) / 2;
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// The normal's value at the centre of each of the equally likely bins, scaled to unit variance.
const std::array<float, kQuantiles>& quantile_table() {
  static const std::array<float, kQuantiles> table = [] {
    std::array<double, kQuantiles> x{};
    double sum_sq = 0;
    // The lower half by bisection, the upper half its mirror image (the normal is symmetric).
    for (std::size_t i = 0; i < kQuantiles / 2; ++i) {
      x[i] = normal_quantile((static_cast<double>(i) + 0.5) / kQuantiles);
      x[kQuantiles - 1 - i] = -x[i];
      sum_sq += 2 * x[i] * x[i];
    }
    const double scale = 1.0 / std::sqrt(sum_sq / kQuantiles);
    std::array<float, kQuantiles> values{};
    for (std::size_t i = 0; i < kQuantiles; ++i) values[i] = static_cast<float>(x[i] * scale);
    return values;
  }();
  return table;
}

// splitmix64 (Steele, Lea and Flood 2014): one 64-bit output, four 16-bit quantile indices.
constexpr std::uint64_t kSplitmixIncrement = 0x9e3779b97f4a7c15ULL;

std::uint64_t next_splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += kSplitmixIncrement);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

template <int Channels>
void fill_standard_normal(std::mt19937_64& rng, Image<float, Channels>& field) {
  const std::array<float, kQuantiles>& table = quantile_table();
  const std::uint64_t first_state = rng();
  const std::size_t row_values = std::size_t(field.width_px()) * Channels;
  // splitmix64 advances its state by a constant per output, so each row's start is known in
  // closed form and rows fill in parallel with the same values as one pass in order.
  const std::uint64_t outputs_per_row = row_values / 4 + 1;
  for_row_stripes(field.height_px(), [&](int y_begin, int y_end) {
    std::uint64_t state = first_state + std::uint64_t(y_begin) * outputs_per_row * kSplitmixIncrement;
    for (int y = y_begin; y < y_end; ++y) {
      float* out = field.row(y);
      std::size_t i = 0;
      for (; i + 4 <= row_values; i += 4) {
        const std::uint64_t bits = next_splitmix(state);
        out[i] = table[bits & 0xffff];
        out[i + 1] = table[(bits >> 16) & 0xffff];
        out[i + 2] = table[(bits >> 32) & 0xffff];
        out[i + 3] = table[bits >> 48];
      }
      // One more output for the row's tail, drawn even when there is none (as it always was).
      for (const std::uint64_t bits = next_splitmix(state); i < row_values; ++i)
        out[i] = table[(bits >> (16 * (i % 4))) & 0xffff];
    }
  });
}

// The camera's colour and the depth image.
template void fill_standard_normal<1>(std::mt19937_64&, Image<float, 1>&);
template void fill_standard_normal<3>(std::mt19937_64&, Image<float, 3>&);

}  // namespace avt
