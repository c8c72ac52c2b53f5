#include "app/studio/rate_meter.h"

namespace avt {

void RateMeter::tick(double now_s) {
  times_s_.push_back(now_s);
  expire(now_s);
}

void RateMeter::expire(double now_s) {
  while (!times_s_.empty() && times_s_.front() < now_s - window_s_) times_s_.pop_front();
}

double RateMeter::rate(double now_s) {
  expire(now_s);
  if (times_s_.size() < 2) return 0;
  // Intervals between the events seen, over the time they span.
  const double span = times_s_.back() - times_s_.front();
  return span > 0 ? (times_s_.size() - 1) / span : 0;
}

}  // namespace avt
