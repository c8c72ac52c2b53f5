#pragma once
// The sensor read-out's parallel loop: `body(begin, end)` over a few contiguous stripes of
// [0, count) on OpenCV's thread pool (row_stripes.cpp, so this header pulls in no OpenCV).
// Every caller's work per row (or column) depends on that row alone, so the result is the same
// for any thread count and any split; inside a parallel_for_ already running (VectorEnv's),
// OpenCV runs the stripes in turn on the caller's thread.
#include <functional>

namespace avt {

void for_row_stripes(int count, const std::function<void(int begin, int end)>& body);

}  // namespace avt
