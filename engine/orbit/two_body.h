#pragma once
// Two-body motion about the Earth (point mass, optionally with J2), in double precision in the
// Earth-centred inertial frame E. Earth-centred positions do not fit Bullet's single
// precision, so reference orbits are integrated here and the bodies in Bullet feel only the
// differential acceleration (engine/orbit/relative_dynamics.h).
#include <Eigen/Core>

namespace avt {

struct OrbitState {
  Eigen::Vector3d r_E_m = Eigen::Vector3d::Zero();    // m, position in E
  Eigen::Vector3d v_E_mps = Eigen::Vector3d::Zero();  // m/s, velocity in E
};

// m/s^2 in E: -mu r / |r|^3, plus J2's oblateness term when `j2` (z of E is the Earth's axis).
Eigen::Vector3d gravity_E(const Eigen::Vector3d& r_E_m, bool j2);

// One classical fourth-order Runge-Kutta step of dt_s.
OrbitState rk4_step(const OrbitState& s, double dt_s, bool j2);

// J/kg, point-mass specific energy v^2/2 - mu/r (conserved without J2).
double specific_energy(const OrbitState& s);
// m^2/s, specific angular momentum r x v (conserved without J2).
Eigen::Vector3d angular_momentum(const OrbitState& s);

// A circular orbit of `altitude_m`, inclination i, right ascension of the ascending node raan
// and argument of latitude u at t = 0 (all rad).
OrbitState circular_orbit(double altitude_m, double inclination_rad, double raan_rad, double arg_latitude_rad);
// The orbit of semi-major axis a (m), eccentricity e, inclination i, RAAN, argument of perigee
// w and argument of latitude u = w + true anomaly at t = 0 (angles in rad).
OrbitState orbit_from_elements(double a_m, double e, double inclination_rad, double raan_rad, double arg_perigee_rad,
                               double arg_latitude_rad);
// rad/s, the mean motion sqrt(mu / a^3) of a circular orbit of radius a.
double mean_motion(double semi_major_axis_m);
// rad, the right ascension of the ascending node of an orbit state.
double raan_of(const OrbitState& s);

}  // namespace avt
