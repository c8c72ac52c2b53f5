#include "app/studio/sim/session_stats.h"

namespace avt {

void SessionStats::add_episode(int length_steps, double episode_return) {
  ++episodes_;
  total_length_ += length_steps;
  total_return_ += episode_return;
}

}  // namespace avt
