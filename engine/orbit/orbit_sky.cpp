#include "engine/orbit/orbit_sky.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/io/utc_date.h"
#include "engine/orbit/earth.h"
#include "engine/orbit/earth_shadow.h"
#include "engine/orbit/sun_ephemeris.h"

namespace avt {

OrbitSkyModel orbit_sky_model(const OrbitSpec& orbit, EclipseModel shadow) {
  OrbitSkyModel model;
  model.orbit = orbit;
  model.shadow = shadow;
  if (orbit.sun_direction_E.squaredNorm() > 0) {
    model.to_sun_E = -orbit.sun_direction_E.normalized();
  } else if (const std::optional<double> jd = julian_date_utc(orbit.date)) {
    model.to_sun_E = sun_unit_E(*jd);
    model.greenwich_angle_rad = greenwich_angle_rad(*jd);
  }
  return model;
}

OrbitSky orbit_sky(const OrbitSkyModel& model, const OrbitalState& state, double time_s) {
  return orbit_sky_at(model, reference_state_at(model.orbit, state, time_s), time_s);
}

OrbitSky orbit_sky_at(const OrbitSkyModel& model, const OrbitState& reference, double time_s) {
  // I = L turned by the boresight, and L follows the reference point: R_I_E = R_I_L R_L_E(t).
  OrbitSky sky;
  sky.R_I_E = R_L_I(model.orbit.boresight).transpose() * R_E_L(reference).transpose();
  sky.sun_direction_I = sky.R_I_E * -model.to_sun_E;
  const double radius_m = reference.r_E_m.norm();
  sky.nadir_I = sky.R_I_E * (-reference.r_E_m / radius_m);
  sky.altitude_m = radius_m - kEarthRadius_m;
  if (model.shadow == EclipseModel::Cylindrical)
    sky.sun_factor = cylindrical_sun_factor(reference.r_E_m, model.to_sun_E);
  else if (model.shadow == EclipseModel::Conical)
    sky.sun_factor = conical_sun_factor(reference.r_E_m, model.to_sun_E);
  // The Earth turns under E at its sidereal rate.
  const double turn_rad = model.greenwich_angle_rad + kEarthRotation_radps * time_s;
  sky.R_I_F = sky.R_I_E * Eigen::AngleAxisd(turn_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return sky;
}

}  // namespace avt
