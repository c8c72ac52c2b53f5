#pragma once
// Caps the UI's frame rate, so that the UI leaves the CPU to the simulation (llvmpipe draws on
// the same cores) instead of spinning at hundreds of frames per second.
#include <chrono>
#include <thread>

namespace avt {

class FrameLimiter {
 public:
  explicit FrameLimiter(double max_fps) : period_(std::chrono::duration<double>(1.0 / max_fps)) {}
  // Sleeps until the next frame is due; a late frame restarts the schedule instead of bursting.
  void wait() {
    const auto now = Clock::now();
    next_ += std::chrono::duration_cast<Clock::duration>(period_);
    if (next_ < now) next_ = now;
    std::this_thread::sleep_until(next_);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::duration<double> period_;  // s per frame
  Clock::time_point next_ = Clock::now();
};

}  // namespace avt
