#include "engine/render/depth_conversion.h"

namespace avt {

// The quotient is taken for every pixel (at d = 1 it is f, finite) and then selected. Without
// -fno-trapping-math GCC keeps the select a branch, as the division might trap, and the loop
// stays scalar.
void window_to_metric_depth(const float* d, float* z, int count, float n, float f) {
  for (int i = 0; i < count; ++i) {
    const float metric = 2.0f * f * n / ((f + n) - (2.0f * d[i] - 1.0f) * (f - n));
    z[i] = d[i] >= 1.0f ? 0.0f : metric;
  }
}

}  // namespace avt
