#include "noise.h"

#include <cmath>

namespace avt::assets {

namespace {

// Integer avalanche hash (lowbias32 by C. Wellons).
std::uint32_t mix(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Quintic fade so the noise has continuous first and second derivatives.
double fade(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

double lerp(double a, double b, double t) { return a + (b - a) * t; }

}  // namespace

double ValueNoise::lattice(int x, int y, int z) const {
  std::uint32_t h = mix(seed_ ^ 0x9e3779b9u);
  h = mix(h ^ static_cast<std::uint32_t>(x));
  h = mix(h ^ static_cast<std::uint32_t>(y));
  h = mix(h ^ static_cast<std::uint32_t>(z));
  return static_cast<double>(h) / 2147483647.5 - 1.0;
}

double ValueNoise::at(const Eigen::Vector3d& p) const {
  // Trilinear blend of the eight lattice values around p, with faded weights.
  const double fx = std::floor(p.x()), fy = std::floor(p.y()), fz = std::floor(p.z());
  const int x = static_cast<int>(fx), y = static_cast<int>(fy), z = static_cast<int>(fz);
  const double tx = fade(p.x() - fx), ty = fade(p.y() - fy), tz = fade(p.z() - fz);
  const double c00 = lerp(lattice(x, y, z), lattice(x + 1, y, z), tx);
  const double c10 = lerp(lattice(x, y + 1, z), lattice(x + 1, y + 1, z), tx);
  const double c01 = lerp(lattice(x, y, z + 1), lattice(x + 1, y, z + 1), tx);
  const double c11 = lerp(lattice(x, y + 1, z + 1), lattice(x + 1, y + 1, z + 1), tx);
  return lerp(lerp(c00, c10, ty), lerp(c01, c11, ty), tz);
}

double ValueNoise::fbm(const Eigen::Vector3d& p, int octaves) const {
  double sum = 0.0, amplitude = 1.0, norm = 0.0, frequency = 1.0;
  for (int i = 0; i < octaves; ++i) {
    // Offset each octave so lattice points of different octaves do not line up.
    sum += amplitude * at(p * frequency + Eigen::Vector3d(17.3 * i, 5.1 * i, 11.7 * i));
    norm += amplitude;
    amplitude *= 0.5;
    frequency *= 2.0;
  }
  return sum / norm;
}

}  // namespace avt::assets
