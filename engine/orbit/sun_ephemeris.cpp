#include "engine/orbit/sun_ephemeris.h"

#include <cmath>
#include <numbers>

namespace avt {

namespace {

constexpr double kJ2000 = 2451545.0;  // days, JD of 2000-01-01T12:00 TT (UTC - TT, about a minute, is ignored)
constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

// The sun's ecliptic longitude and the obliquity of the ecliptic (rad), after the Almanac.
struct EclipticSun {
  double longitude_rad;
  double obliquity_rad;
};

EclipticSun ecliptic_sun(double jd) {
  const double n = jd - kJ2000;
  const double mean_longitude_deg = 280.460 + 0.9856474 * n;  // aberration included
  const double g = (357.528 + 0.9856003 * n) * kRadiansPerDegree;  // mean anomaly
  const double longitude_deg = mean_longitude_deg + 1.915 * std::sin(g) + 0.020 * std::sin(2 * g);
  return {longitude_deg * kRadiansPerDegree, (23.439 - 0.0000004 * n) * kRadiansPerDegree};
}

}  // namespace

Eigen::Vector3d sun_unit_E(double jd) {
  // The sun lies on the ecliptic (latitude 0): turn its longitude by the obliquity about x.
  const EclipticSun s = ecliptic_sun(jd);
  const double c = std::cos(s.longitude_rad), l = std::sin(s.longitude_rad);
  return {c, std::cos(s.obliquity_rad) * l, std::sin(s.obliquity_rad) * l};
}

double sun_declination_rad(double jd) {
  const EclipticSun s = ecliptic_sun(jd);
  return std::asin(std::sin(s.obliquity_rad) * std::sin(s.longitude_rad));
}

double greenwich_angle_rad(double jd) {
  const double deg = std::fmod(280.46061837 + 360.98564736629 * (jd - kJ2000), 360.0);
  return (deg < 0 ? deg + 360.0 : deg) * kRadiansPerDegree;
}

}  // namespace avt
