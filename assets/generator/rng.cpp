#include "rng.h"

#include <cmath>

namespace avt::assets {

std::uint32_t hashName(std::string_view name) {
  std::uint32_t h = 2166136261u;
  for (char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619u;
  }
  return h;
}

Rng::Rng(std::string_view name) : engine_(hashName(name)) {}

std::uint32_t Rng::raw() { return static_cast<std::uint32_t>(engine_()); }

double Rng::uniform(double lo, double hi) {
  // Map the 32-bit draw to the centre of one of 2^32 equal bins in [0, 1).
  const double unit = (static_cast<double>(raw()) + 0.5) / 4294967296.0;
  return lo + (hi - lo) * unit;
}

int Rng::integer(int lo, int hi) {
  const auto span = static_cast<std::uint32_t>(hi - lo + 1);
  return lo + static_cast<int>(raw() % span);
}

bool Rng::chance(double p) { return uniform(0.0, 1.0) < p; }

Eigen::Vector3d Rng::unitVector() {
  // Archimedes: z uniform in [-1, 1] and longitude uniform gives a uniform sphere point.
  const double z = uniform(-1.0, 1.0);
  const double phi = uniform(0.0, 2.0 * M_PI);
  const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {s * std::cos(phi), s * std::sin(phi), z};
}

}  // namespace avt::assets
