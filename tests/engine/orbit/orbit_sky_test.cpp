// The sky seen from the reference orbit against the geometry: a sun in the orbit plane turns
// in I at the mean motion n (the angle between sun_I at t and t + dt is n dt), the Earth stays
// at nadir (-x of L: image down under the V-bar boresight), the altitude is the orbit's, the
// integrated two-body reference gives hcw's circular sky, and a date's sun is the ephemeris's.
#include "engine/orbit/orbit_sky.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

#include "engine/io/utc_date.h"
#include "engine/orbit/earth.h"
#include "engine/orbit/earth_shadow.h"
#include "engine/orbit/sun_ephemeris.h"

namespace avt {
namespace {

constexpr double kPi = std::numbers::pi;

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// An equatorial 500 km hcw orbit with the sun on the equator (in the orbit plane).
OrbitSpec equatorial(OrbitModel model) {
  OrbitSpec o;
  o.model = model;
  o.altitude_km = 500;
  o.inclination_deg = 0;
  o.argument_of_latitude_deg = 30;
  o.sun_direction_E = {-1, 0, 0};  // the sunlight travels to -x: the sun is at +x
  return o;
}

TEST(OrbitSky, SunInTheOrbitPlaneTurnsAtTheMeanMotion) {
  const OrbitSkyModel model = orbit_sky_model(equatorial(OrbitModel::Hcw), EclipseModel::Schedule);
  const double n = reference_mean_motion(model.orbit);
  const OrbitalState none;
  for (double t : {0.0, 100.0, 2000.0})
    for (double dt : {1.0, 100.0, 1000.0}) {
      const OrbitSky a = orbit_sky(model, none, t), b = orbit_sky(model, none, t + dt);
      EXPECT_NEAR(angle_between(a.sun_direction_I, b.sun_direction_I), n * dt, 1e-9) << t << " " << dt;
      // The Earth stays at nadir, straight down the image (y of I) under the V-bar boresight.
      EXPECT_LT((b.nadir_I - Eigen::Vector3d::UnitY()).norm(), 1e-12);
      EXPECT_NEAR(b.altitude_m, 500e3, 1e-6);
      EXPECT_NEAR(b.sun_direction_I.norm(), 1.0, 1e-12);
    }
  // In the orbit plane, the sun stays in I's plane square to the orbit normal (-x of I).
  EXPECT_NEAR(orbit_sky(model, none, 1234).sun_direction_I.x(), 0.0, 1e-12);
}

TEST(OrbitSky, SunStandsWhereTheArgumentOfLatitudeSaysItDoes) {
  // At u = 30 deg and the sun at +x of E, the sun is 30 deg behind the zenith, towards the
  // anti-flight side: from the reference point, the sun lies along cos 30 x_L - sin 30 y_L.
  const OrbitSkyModel model = orbit_sky_model(equatorial(OrbitModel::Hcw), EclipseModel::Schedule);
  const OrbitSky sky = orbit_sky(model, OrbitalState{}, 0);
  const Eigen::Matrix3d R_I_L = R_L_I(Boresight::VBar).transpose();
  const Eigen::Vector3d to_sun_I = R_I_L * Eigen::Vector3d(std::cos(kPi / 6), -std::sin(kPi / 6), 0);
  EXPECT_LT((sky.sun_direction_I + to_sun_I).norm(), 1e-12);
  // The stars' frame is E: its x axis (towards the sun here) is the sun's direction in I.
  EXPECT_LT((sky.R_I_E * Eigen::Vector3d::UnitX() - to_sun_I).norm(), 1e-12);
}

TEST(OrbitSky, IntegratedTwoBodyReferenceGivesTheCircularSky) {
  const OrbitSpec orbit = equatorial(OrbitModel::TwoBody);
  const OrbitSkyModel model = orbit_sky_model(orbit, EclipseModel::Conical);
  const OrbitSkyModel circular = orbit_sky_model(equatorial(OrbitModel::Hcw), EclipseModel::Conical);
  OrbitalState state;
  state.reference = reference_orbit_start(orbit);
  const double h = 0.1;
  for (int i = 0; i < 10000; ++i) state.reference = rk4_step(state.reference, h, false);
  const double t = 10000 * h;
  const OrbitSky a = orbit_sky(model, state, t), b = orbit_sky(circular, OrbitalState{}, t);
  EXPECT_LT(angle_between(a.sun_direction_I, b.sun_direction_I), 1e-7);
  EXPECT_LT(angle_between(a.nadir_I, b.nadir_I), 1e-7);
  EXPECT_NEAR(a.altitude_m, b.altitude_m, 1e-3);
}

TEST(OrbitSky, EclipseFollowsTheShadowModel) {
  // u = 180 deg: the reference point is straight behind the Earth.
  OrbitSpec orbit = equatorial(OrbitModel::Hcw);
  orbit.argument_of_latitude_deg = 180;
  EXPECT_EQ(orbit_sky(orbit_sky_model(orbit, EclipseModel::Cylindrical), OrbitalState{}, 0).sun_factor, 0.0);
  EXPECT_EQ(orbit_sky(orbit_sky_model(orbit, EclipseModel::Conical), OrbitalState{}, 0).sun_factor, 0.0);
  EXPECT_EQ(orbit_sky(orbit_sky_model(orbit, EclipseModel::Schedule), OrbitalState{}, 0).sun_factor, 1.0);
  orbit.argument_of_latitude_deg = 0;  // under the sun
  EXPECT_EQ(orbit_sky(orbit_sky_model(orbit, EclipseModel::Conical), OrbitalState{}, 0).sun_factor, 1.0);
}

TEST(OrbitSky, DateGivesTheEphemerisSunAndTheEarthsTurn) {
  OrbitSpec orbit = equatorial(OrbitModel::Hcw);
  orbit.sun_direction_E.setZero();
  orbit.date = "2024-06-20T20:51:00Z";
  const OrbitSkyModel model = orbit_sky_model(orbit, EclipseModel::Schedule);
  const double jd = *julian_date_utc(orbit.date);
  EXPECT_LT((model.to_sun_E - sun_unit_E(jd)).norm(), 1e-15);
  EXPECT_EQ(model.greenwich_angle_rad, greenwich_angle_rad(jd));
  // Solstice, equatorial orbit: the sun stands 23.44 deg out of the orbit plane (x of I is -z_L).
  const OrbitSky sky = orbit_sky(model, OrbitalState{}, 0);
  EXPECT_NEAR(std::asin(sky.sun_direction_I.x()) * 180 / kPi, 23.44, 0.1);
  // The Earth-fixed frame turns at the Earth's rate in E.
  const OrbitSky later = orbit_sky(model, OrbitalState{}, 600);
  const Eigen::Matrix3d R_E_F0 = sky.R_I_E.transpose() * sky.R_I_F;
  const Eigen::Matrix3d R_E_F1 = later.R_I_E.transpose() * later.R_I_F;
  EXPECT_NEAR(angle_between(R_E_F0.col(0), R_E_F1.col(0)), kEarthRotation_radps * 600, 1e-12);
}

}  // namespace
}  // namespace avt
