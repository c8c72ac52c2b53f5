#pragma once
// The sensor read-out's parallel loop: `body(begin, end)` over a few contiguous stripes of
// [0, count) on OpenCV's thread pool. Every caller's work per row (or column) depends on that
// row alone, so the result is the same for any thread count and any split; inside a
// parallel_for_ already running (VectorEnv's), OpenCV runs the stripes in turn on the caller's
// thread.
#include <opencv2/core/utility.hpp>

namespace avt {

template <typename Body>
void for_row_stripes(int count, const Body& body) {
  // Four stripes: enough to balance two cores, few enough that waking the pool costs little
  // against a 256-row frame.
  constexpr double kStripes = 4;
  cv::parallel_for_(cv::Range(0, count), [&](const cv::Range& r) { body(r.start, r.end); }, kStripes);
}

}  // namespace avt
