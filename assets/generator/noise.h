// Smooth 3-D value noise, used for asteroid shapes and rock albedo.
//
// Hash-based (no permutation table), so a noise field is fully defined by its 32-bit seed
// and is identical on every platform.
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace avt::assets {

class ValueNoise {
 public:
  explicit ValueNoise(std::uint32_t seed) : seed_(seed) {}

  // Smooth noise in [-1, 1] with features about one unit apart.
  double at(const Eigen::Vector3d& p) const;
  // Fractal sum of `octaves` layers, each twice the frequency and half the amplitude of the
  // one before; normalised to roughly [-1, 1].
  double fbm(const Eigen::Vector3d& p, int octaves) const;

 private:
  // Pseudo-random value in [-1, 1] at an integer lattice point.
  double lattice(int x, int y, int z) const;

  std::uint32_t seed_;
};

}  // namespace avt::assets
