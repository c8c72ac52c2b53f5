#include "engine/orbit/earth_shadow.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/orbit/earth.h"

namespace avt {

double cylindrical_sun_factor(const Eigen::Vector3d& r, const Eigen::Vector3d& to_sun) {
  // Behind the Earth (the night side) and within R of the shadow's axis.
  const double along = r.dot(to_sun);
  if (along >= 0) return 1.0;
  return (r - along * to_sun).squaredNorm() < kEarthRadius_m * kEarthRadius_m ? 0.0 : 1.0;
}

double conical_sun_factor(const Eigen::Vector3d& r, const Eigen::Vector3d& to_sun, double a) {
  // Seen from the point: the sun's disc (radius a) and the Earth's (radius b), c apart.
  const double distance = r.norm();
  const double b = std::asin(std::min(1.0, kEarthRadius_m / distance));
  const double c = std::acos(std::clamp(-r.dot(to_sun) / distance, -1.0, 1.0));
  if (c >= a + b) return 1.0;  // the discs do not overlap
  if (c <= b - a) return 0.0;  // umbra: the Earth covers the sun
  if (c <= a - b) return 1.0 - (b * b) / (a * a);  // annular (the Earth smaller than the sun)
  // Penumbra: the area of the two discs' overlap.
  const double x = (c * c + a * a - b * b) / (2 * c);
  const double y = std::sqrt(std::max(0.0, a * a - x * x));
  const double overlap = a * a * std::acos(std::clamp(x / a, -1.0, 1.0)) +
                         b * b * std::acos(std::clamp((c - x) / b, -1.0, 1.0)) - c * y;
  return std::clamp(1.0 - overlap / (std::numbers::pi * a * a), 0.0, 1.0);
}

}  // namespace avt
