#include "agents/dqn/frame_history.h"

#include <algorithm>

namespace avt {

void FrameHistory::reset(const Frame& first) {
  frames_.assign(spec_.history, first);
  rebuild();
}

void FrameHistory::push(const Frame& frame) {
  if (frames_.empty()) return reset(frame);
  frames_.pop_front();
  frames_.push_back(frame);
  rebuild();
}

void FrameHistory::rebuild() {
  state_.resize(spec_.state_bytes());
  auto out = state_.begin();
  for (const Frame& frame : frames_) out = std::copy(frame.begin(), frame.end(), out);
}

}  // namespace avt
