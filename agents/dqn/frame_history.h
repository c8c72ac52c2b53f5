#pragma once
// The last k frames as one network state (oldest first). After reset the first frame fills
// every slot, exactly as the replay buffer pads states at an episode's start.
#include <cstdint>
#include <deque>
#include <vector>

#include "agents/dqn/frame_encoder.h"

namespace avt {

class FrameHistory {
 public:
  explicit FrameHistory(const NetworkSpec& spec) : spec_(spec) {}
  // Starts an episode: every slot holds `first`.
  void reset(const Frame& first);
  void push(const Frame& frame);
  // An agent's frame: the episode's first (reset) or the next (push). Clears `starts_episode`.
  void take(const Frame& frame, bool& starts_episode) {
    starts_episode ? reset(frame) : push(frame);
    starts_episode = false;
  }
  // spec.state_bytes() bytes: k frames of planar uint8, oldest first.
  const std::vector<std::uint8_t>& state() const { return state_; }

 private:
  void rebuild();

  NetworkSpec spec_;
  std::deque<Frame> frames_;
  std::vector<std::uint8_t> state_;
};

}  // namespace avt
