#pragma once
// Hands the newest value from one thread to another without either waiting on the other's
// work: a mutex-protected exchange slot between the writer's back buffer and the reader's
// front buffer (double buffering on each side of the slot). Both sides only ever swap under
// the lock, so buffers (and their allocations) circulate and nothing is copied there.
// A value taken by the reader is its own until it swaps it back: it must not keep views
// (cv::Mat headers) of it past the next take().
#include <mutex>
#include <utility>

namespace avt {

template <typename T>
class LatestValue {
 public:
  // Writer: swaps its filled buffer in; receives an older buffer to fill next time.
  void publish(T& filled) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::swap(filled, slot_);
    fresh_ = true;
  }
  // Reader: swaps the newest value into `front` if one arrived since the last take.
  bool take(T& front) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!fresh_) return false;
    std::swap(front, slot_);
    fresh_ = false;
    return true;
  }

 private:
  std::mutex mutex_;
  T slot_;
  bool fresh_ = false;  // slot_ holds a value the reader has not taken
};

}  // namespace avt
