#pragma once
// Events per second over a sliding window: UI frames/s, simulation steps/s.
#include <deque>

namespace avt {

class RateMeter {
 public:
  explicit RateMeter(double window_s = 1.0) : window_s_(window_s) {}
  // Records one event at time `now_s` (any monotonic clock, s).
  void tick(double now_s);
  // Events per second within the window ending at `now_s`; 0 before two events.
  double rate(double now_s);

 private:
  void expire(double now_s);
  double window_s_;            // s
  std::deque<double> times_s_; // s, event times inside the window
};

}  // namespace avt
