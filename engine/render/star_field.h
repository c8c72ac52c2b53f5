#pragma once
// A fixed, deterministic star field: a few thousand points uniformly over the sky of I, most
// of them faint, drawn as one-pixel points (engine-internal GL class; the catalogue is plain).
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/render/intrinsics.h"

namespace avt {

struct Star {
  Eigen::Vector3f direction_I;  // unit, from the observer towards the star, in I
  float brightness = 0;         // unitless in (0, 1], 1 for the brightest
};

inline constexpr int kStarCount = 4000;  // over the whole sky: about 320 per steradian

// The same `count` stars for the same seed on every platform (raw mt19937 output only).
std::vector<Star> star_catalogue(int count = kStarCount, std::uint32_t seed = 0x5eed5a7u);

class StarField {
 public:
  StarField();  // uploads the catalogue; needs a current GL context
  ~StarField();
  StarField(const StarField&) = delete;
  StarField& operator=(const StarField&) = delete;
  // Points added into the current viewport (the caller turns depth off), alpha (the object
  // id) kept. grey: the brightest star's level in [0, 1]. Stars within the Earth's disc
  // (angle to nadir_C below acos(cos_disc); cos_disc > 1 for no Earth) are not drawn.
  void draw(const Intrinsics& k, const Eigen::Matrix3d& R_C_I, double grey, const Eigen::Vector3d& nadir_C,
            double cos_disc);

 private:
  struct Gl;
  std::unique_ptr<Gl> gl_;
};

}  // namespace avt
