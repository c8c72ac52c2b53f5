#pragma once
// The sky seen from the reference orbit (docs/orbit.md, "Lighting from the orbit"): the sun,
// fixed in the Earth-centred inertial frame E, turns in I as the reference point's LVLH frame
// turns about the Earth; the Earth's centre is at nadir (-x of L); the sun goes off in the
// Earth's shadow at the reference point's position.
#include <Eigen/Core>

#include "engine/orbit/relative_dynamics.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// What a scene's orbit fixes of its sky, computed once when the world is compiled.
struct OrbitSkyModel {
  OrbitSpec orbit;                                   // the reference orbit and the boresight
  EclipseModel shadow = EclipseModel::Schedule;      // the Earth's shadow model (schedule: none here)
  Eigen::Vector3d to_sun_E = Eigen::Vector3d::UnitX();  // unit, from the Earth's centre towards the sun, in E
  double greenwich_angle_rad = 0;                    // rad, the Earth-fixed frame's turn about z_E at t = 0
};

// The model of `orbit`: its sun from `orbit.sun_direction_E` (the sunlight's travel direction)
// or else from `orbit.date` by the solar ephemeris (which also sets the Earth's turn at t = 0;
// with a sun vector it is 0, Greenwich on x_E). The date must parse (the scene's rules check it).
OrbitSkyModel orbit_sky_model(const OrbitSpec& orbit, EclipseModel shadow);

// One frame's sky.
struct OrbitSky {
  Eigen::Vector3d sun_direction_I = Eigen::Vector3d::UnitZ();  // unit, the sunlight's travel direction in I
  Eigen::Vector3d nadir_I = Eigen::Vector3d::UnitY();  // unit, from the reference point to the Earth's centre, in I
  double altitude_m = 500e3;                           // m, the reference point's height above R_E
  double sun_factor = 1.0;                             // unitless in [0, 1], the Earth's shadow (1 under schedule)
  Eigen::Matrix3d R_I_E = Eigen::Matrix3d::Identity();  // E into I (the stars are fixed in E)
  Eigen::Matrix3d R_I_F = Eigen::Matrix3d::Identity();  // the Earth-fixed F (x: longitude 0, z: north) into I
};

// The sky at episode time time_s, the reference point taken from `state` (reference_state_at).
OrbitSky orbit_sky(const OrbitSkyModel& model, const OrbitalState& state, double time_s);
// The same for the reference point at `reference` (in E) at time_s.
OrbitSky orbit_sky_at(const OrbitSkyModel& model, const OrbitState& reference, double time_s);

}  // namespace avt
