// The solar ephemeris against the seasons: the sun's declination at the 2024 solstices is the
// obliquity (+-23.44 deg) and at the equinoxes 0, within 0.1 deg (the formula's own accuracy
// is 0.01 deg); Greenwich sidereal time at J2000 is the IAU value.
#include "engine/orbit/sun_ephemeris.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/io/utc_date.h"

namespace avt {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double declination_deg(const char* date) { return sun_declination_rad(*julian_date_utc(date)) * kDegPerRad; }

TEST(SunEphemeris, DeclinationAtTheSolsticesAndEquinoxes) {
  // The 2024 seasons (UTC, to the minute).
  EXPECT_NEAR(declination_deg("2024-03-20T03:06:00Z"), 0.0, 0.1);
  EXPECT_NEAR(declination_deg("2024-06-20T20:51:00Z"), 23.44, 0.1);
  EXPECT_NEAR(declination_deg("2024-09-22T12:44:00Z"), 0.0, 0.1);
  EXPECT_NEAR(declination_deg("2024-12-21T09:21:00Z"), -23.44, 0.1);
}

TEST(SunEphemeris, DirectionIsAUnitVectorAlongTheSeasons) {
  // At the March equinox the sun is at the equinox itself (+x of E); at the June solstice at
  // right ascension 90 deg; at the September equinox at -x.
  const Eigen::Vector3d march = sun_unit_E(*julian_date_utc("2024-03-20T03:06:00Z"));
  EXPECT_NEAR(march.norm(), 1.0, 1e-12);
  EXPECT_NEAR(std::acos(march.x()) * kDegPerRad, 0.0, 0.1);
  const Eigen::Vector3d june = sun_unit_E(*julian_date_utc("2024-06-20T20:51:00Z"));
  EXPECT_NEAR(std::atan2(june.y(), june.x()) * kDegPerRad, 90.0, 0.1);
  EXPECT_NEAR(std::asin(june.z()) * kDegPerRad, declination_deg("2024-06-20T20:51:00Z"), 1e-9);
  const Eigen::Vector3d september = sun_unit_E(*julian_date_utc("2024-09-22T12:44:00Z"));
  EXPECT_NEAR(std::acos(-september.x()) * kDegPerRad, 0.0, 0.1);
}

TEST(SunEphemeris, GreenwichSiderealTime) {
  // GMST at J2000.0 is 280.46061837 deg; one sidereal day (86164.0905 s) later, the same.
  EXPECT_NEAR(greenwich_angle_rad(2451545.0) * kDegPerRad, 280.46061837, 1e-9);
  const double sidereal_day_days = 86164.0905 / 86400.0;
  EXPECT_NEAR(greenwich_angle_rad(2451545.0 + sidereal_day_days) * kDegPerRad, 280.46061837, 1e-4);
}

}  // namespace
}  // namespace avt
