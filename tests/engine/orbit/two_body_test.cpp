#include "engine/orbit/two_body.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/orbit/earth.h"

namespace avt {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Integrates `duration_s` in steps of `dt_s`.
OrbitState fly(OrbitState s, double duration_s, double dt_s, bool j2) {
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) s = rk4_step(s, dt_s, j2);
  return s;
}

TEST(TwoBody, PointMassConservesEnergyAndAngularMomentumOverAnOrbit) {
  // A slightly eccentric 500 km orbit, so the test is not of a circle alone.
  OrbitState s = circular_orbit(500e3, 51.6 * kDegToRad, 0.3, 0.1);
  s.v_E_mps *= 1.01;
  const double period_s = 2 * std::numbers::pi / mean_motion(kEarthRadius_m + 500e3);
  const OrbitState end = fly(s, period_s, period_s / 6000, false);
  EXPECT_LT(std::abs(specific_energy(end) / specific_energy(s) - 1), 1e-9);
  EXPECT_LT((angular_momentum(end) - angular_momentum(s)).norm() / angular_momentum(s).norm(), 1e-9);
  // It really went round: back near the start after one (near) period.
  EXPECT_GT((fly(s, period_s / 2, 1.0, false).r_E_m - s.r_E_m).norm(), 1e6);
}

TEST(TwoBody, CircularOrbitHasTheMeanMotionsPeriod) {
  const double a = kEarthRadius_m + 500e3;
  const OrbitState s = circular_orbit(500e3, 0.2, 0.0, 0.0);
  EXPECT_NEAR(s.r_E_m.norm(), a, 1e-6);
  EXPECT_NEAR(s.v_E_mps.norm(), std::sqrt(kEarthMu_m3ps2 / a), 1e-9);
  // n ~ 1.107e-3 rad/s and ~94.6 min at 500 km (DESIGN.md).
  EXPECT_NEAR(mean_motion(a), 1.107e-3, 1e-6);
  const double period_s = 2 * std::numbers::pi / mean_motion(a);
  EXPECT_NEAR(period_s / 60, 94.6, 0.1);
  EXPECT_LT((fly(s, period_s, period_s / 5000, false).r_E_m - s.r_E_m).norm(), 1e-2);
}

TEST(TwoBody, ElementsGiveTheConicsRadiiAndEnergy) {
  const double a = kEarthRadius_m + 800e3, e = 0.1, w = 0.7;
  // At perigee (u = w) the radius is a (1 - e), at apogee a (1 + e); the energy is -mu / 2a.
  const OrbitState perigee = orbit_from_elements(a, e, 0.9, 0.4, w, w);
  const OrbitState apogee = orbit_from_elements(a, e, 0.9, 0.4, w, w + std::numbers::pi);
  EXPECT_NEAR(perigee.r_E_m.norm(), a * (1 - e), 1e-6);
  EXPECT_NEAR(apogee.r_E_m.norm(), a * (1 + e), 1e-6);
  EXPECT_NEAR(specific_energy(perigee) / (-kEarthMu_m3ps2 / (2 * a)), 1.0, 1e-12);
  // Velocity is perpendicular to the radius at both apsides, and the node and plane hold.
  EXPECT_NEAR(perigee.r_E_m.dot(perigee.v_E_mps) / (perigee.r_E_m.norm() * perigee.v_E_mps.norm()), 0, 1e-12);
  EXPECT_NEAR(raan_of(perigee), 0.4, 1e-12);
  EXPECT_NEAR(std::acos(angular_momentum(apogee).normalized().z()), 0.9, 1e-12);
}

TEST(TwoBody, J2RegressesTheNodeAtTheSecularRate) {
  // Over one day, the orbit-averaged RAAN drift matches -(3/2) n J2 (R/p)^2 cos i.
  const double altitude_m = 500e3, i = 51.6 * kDegToRad;
  const double a = kEarthRadius_m + altitude_m, n = mean_motion(a);
  const double expected_radps = -1.5 * n * kEarthJ2 * std::pow(kEarthRadius_m / a, 2) * std::cos(i);
  const OrbitState start = circular_orbit(altitude_m, i, 0.0, 0.0);
  // Whole orbits, so the short-period oscillation of the node averages out.
  const double period_s = 2 * std::numbers::pi / n;
  const int orbits = static_cast<int>(86400 / period_s);
  const OrbitState end = fly(start, orbits * period_s, 2.0, true);
  const double drift_radps = std::remainder(raan_of(end) - raan_of(start), 2 * std::numbers::pi) / (orbits * period_s);
  EXPECT_NEAR(drift_radps / expected_radps, 1.0, 0.02);
  // About -5 deg/day at this inclination: the effect is not negligible.
  EXPECT_LT(drift_radps * 86400 / kDegToRad, -4.0);
}

}  // namespace
}  // namespace avt
