#include "engine/sensors/row_stripes.h"

#include <opencv2/core/utility.hpp>

namespace avt {

void for_row_stripes(int count, const std::function<void(int begin, int end)>& body) {
  // Four stripes: enough to balance two cores, few enough that waking the pool costs little
  // against a 256-row frame.
  constexpr double kStripes = 4;
  cv::parallel_for_(cv::Range(0, count), [&](const cv::Range& r) { body(r.start, r.end); }, kStripes);
}

}  // namespace avt
