#pragma once
// Turns one camera observation into the network's stored frame: resized to the input side,
// 8-bit, planar (R, G, B[, D]). Depth is divided by the far clip (paper Eq. 16) before it is
// quantised, so training and acting see exactly the same bytes.
#include <cstdint>
#include <vector>

#include "agents/dqn/network_spec.h"
#include "engine/env/observation.h"

namespace avt {

// One frame: spec.frame_bytes() bytes, channel planes of resolution_px x resolution_px.
using Frame = std::vector<std::uint8_t>;

class FrameEncoder {
 public:
  explicit FrameEncoder(const NetworkSpec& spec) : spec_(spec) {}
  // Area-averaged resize (anti-aliased) of colour and depth, then planar uint8.
  void encode(const Observation& observation, Frame& frame) const;

 private:
  NetworkSpec spec_;
};

}  // namespace avt
