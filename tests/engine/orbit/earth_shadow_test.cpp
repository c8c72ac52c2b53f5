// The Earth's shadow along a 500 km circular orbit against the geometry's closed forms: with
// the sun in the orbit plane (beta = 0) the cylindrical eclipse lasts 2 asin(R/r) of the 2 pi
// of an orbit (37.8 %), the conical umbra 2 (asin(R/r) - rho_sun), each penumbra 2 rho_sun / n;
// at beta the cylindrical eclipse's half-angle is acos(sqrt(1 - (R/r)^2) / cos beta), and past
// the critical beta asin(R/r) there is none.
#include "engine/orbit/earth_shadow.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/orbit/earth.h"
#include "engine/orbit/two_body.h"

namespace avt {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kAltitudeM = 500e3;
const double kRadiusM = kEarthRadius_m + kAltitudeM;
const double kEarthDiscRad = std::asin(kEarthRadius_m / kRadiusM);

// The share of one equatorial orbit spent at each sun factor, sampled at `samples` points.
struct ShadowShares {
  double dark = 0;     // factor 0
  double partial = 0;  // 0 < factor < 1
  double mean_partial = 0;  // mean factor over the partial samples
};

template <typename Factor>
ShadowShares shares(const Eigen::Vector3d& to_sun_E, Factor factor, int samples = 720000) {
  ShadowShares s;
  double partial_sum = 0;
  for (int i = 0; i < samples; ++i) {
    const double u = 2 * kPi * (i + 0.5) / samples;
    const double f = factor(Eigen::Vector3d(kRadiusM * std::cos(u), kRadiusM * std::sin(u), 0), to_sun_E);
    if (f == 0) s.dark += 1.0 / samples;
    if (f > 0 && f < 1) {
      s.partial += 1.0 / samples;
      partial_sum += f;
    }
  }
  s.mean_partial = s.partial > 0 ? partial_sum / (s.partial * samples) : 0;
  return s;
}

double cylindrical(const Eigen::Vector3d& r, const Eigen::Vector3d& s) { return cylindrical_sun_factor(r, s); }
double conical(const Eigen::Vector3d& r, const Eigen::Vector3d& s) { return conical_sun_factor(r, s); }

// The sun beta above the orbit plane (the equator), at longitude 0.
Eigen::Vector3d sun_at_beta(double beta_rad) { return {std::cos(beta_rad), 0, std::sin(beta_rad)}; }

TEST(EarthShadow, CylindricalEclipseLastsTheAnalyticFraction) {
  const ShadowShares s = shares(sun_at_beta(0), cylindrical);
  EXPECT_NEAR(kEarthDiscRad / kPi, 0.378, 0.001);  // 68.0 deg of 180 at 500 km
  EXPECT_NEAR(s.dark, kEarthDiscRad / kPi, 1e-5);
  EXPECT_EQ(s.partial, 0);
}

TEST(EarthShadow, ConicalUmbraIsShorterAndThePenumbraMatchesTheSunsDisc) {
  const ShadowShares s = shares(sun_at_beta(0), conical);
  EXPECT_NEAR(s.dark, (kEarthDiscRad - kSunAngularRadius_rad) / kPi, 1e-5);
  EXPECT_LT(s.dark, shares(sun_at_beta(0), cylindrical).dark);
  // Two penumbrae, each 2 rho_sun of argument of latitude: 8.4 s at 500 km.
  const double n = mean_motion(kRadiusM);
  const double penumbra_s = s.partial / 2 * (2 * kPi / n);
  const double expected_s = 2 * kSunAngularRadius_rad / n;
  EXPECT_NEAR(expected_s, 8.41, 0.01);
  EXPECT_NEAR(penumbra_s, expected_s, 0.02 * expected_s);
  // The sun's disc goes in and out symmetrically: half of it on average.
  EXPECT_NEAR(s.mean_partial, 0.5, 0.01);
}

TEST(EarthShadow, ConicalFactorIsTheVisibleShareOfTheSunsDisc) {
  // The point whose Earth limb crosses the sun's centre sees half the disc; a limb at the
  // sun's edge, all of it or none.
  const Eigen::Vector3d to_sun(1, 0, 0);
  const auto at_separation = [&](double c) {
    // c: the angle between the Earth's centre and the sun, seen from the point.
    return conical_sun_factor(kRadiusM * Eigen::Vector3d(-std::cos(c), std::sin(c), 0), to_sun);
  };
  EXPECT_NEAR(at_separation(kEarthDiscRad), 0.5, 1e-3);  // the limb's curvature: 4e-4
  EXPECT_EQ(at_separation(kEarthDiscRad + kSunAngularRadius_rad * 1.001), 1.0);
  EXPECT_EQ(at_separation(kEarthDiscRad - kSunAngularRadius_rad * 1.001), 0.0);
  EXPECT_LT(at_separation(kEarthDiscRad - 0.5 * kSunAngularRadius_rad), 0.5);
  EXPECT_GT(at_separation(kEarthDiscRad + 0.5 * kSunAngularRadius_rad), 0.5);
  // Day side: full sun.
  EXPECT_EQ(conical_sun_factor(Eigen::Vector3d(kRadiusM, 0, 0), to_sun), 1.0);
}

TEST(EarthShadow, BetaAngleShortensTheEclipseAndPastTheCriticalAngleThereIsNone) {
  const double ratio = kEarthRadius_m / kRadiusM;
  for (double beta_deg : {20.0, 45.0, 60.0}) {
    const double beta = beta_deg * kPi / 180;
    const double half_angle = std::acos(std::sqrt(1 - ratio * ratio) / std::cos(beta));
    EXPECT_NEAR(shares(sun_at_beta(beta), cylindrical).dark, half_angle / kPi, 1e-5) << beta_deg;
  }
  EXPECT_NEAR(kEarthDiscRad * 180 / kPi, 68.0, 0.05);
  // Just below the critical angle, a short eclipse; just above, none, in either model.
  EXPECT_GT(shares(sun_at_beta(kEarthDiscRad - 0.005), cylindrical).dark, 0);
  const ShadowShares cylinder_past = shares(sun_at_beta(kEarthDiscRad + 0.0005), cylindrical);
  EXPECT_EQ(cylinder_past.dark + cylinder_past.partial, 0);
  const ShadowShares cone_past = shares(sun_at_beta(kEarthDiscRad + kSunAngularRadius_rad + 0.0005), conical);
  EXPECT_EQ(cone_past.dark + cone_past.partial, 0);
}

}  // namespace
}  // namespace avt
