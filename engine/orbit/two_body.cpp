#include "engine/orbit/two_body.h"

#include <cmath>

#include <Eigen/Geometry>

#include "engine/orbit/earth.h"

namespace avt {

Eigen::Vector3d gravity_E(const Eigen::Vector3d& r, bool j2) {
  const double r2 = r.squaredNorm(), r1 = std::sqrt(r2);
  Eigen::Vector3d a = -kEarthMu_m3ps2 / (r2 * r1) * r;
  if (!j2) return a;
  // J2 (Vallado, Fundamentals of Astrodynamics, eq. 8-31).
  const double k = -1.5 * kEarthJ2 * kEarthMu_m3ps2 * kEarthRadius_m * kEarthRadius_m / (r2 * r2 * r1);
  const double zz = 5 * r.z() * r.z() / r2;
  a += k * Eigen::Vector3d(r.x() * (1 - zz), r.y() * (1 - zz), r.z() * (3 - zz));
  return a;
}

OrbitState rk4_step(const OrbitState& s, double h, bool j2) {
  // The state derivative is (v, a(r)).
  const auto a = [j2](const Eigen::Vector3d& r) { return gravity_E(r, j2); };
  const Eigen::Vector3d k1r = s.v_E_mps, k1v = a(s.r_E_m);
  const Eigen::Vector3d k2r = s.v_E_mps + 0.5 * h * k1v, k2v = a(s.r_E_m + 0.5 * h * k1r);
  const Eigen::Vector3d k3r = s.v_E_mps + 0.5 * h * k2v, k3v = a(s.r_E_m + 0.5 * h * k2r);
  const Eigen::Vector3d k4r = s.v_E_mps + h * k3v, k4v = a(s.r_E_m + h * k3r);
  OrbitState next;
  next.r_E_m = s.r_E_m + h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
  next.v_E_mps = s.v_E_mps + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  return next;
}

double specific_energy(const OrbitState& s) { return 0.5 * s.v_E_mps.squaredNorm() - kEarthMu_m3ps2 / s.r_E_m.norm(); }

Eigen::Vector3d angular_momentum(const OrbitState& s) { return s.r_E_m.cross(s.v_E_mps); }

double mean_motion(double a) { return std::sqrt(kEarthMu_m3ps2 / (a * a * a)); }

OrbitState circular_orbit(double altitude_m, double i, double raan, double u) {
  return orbit_from_elements(kEarthRadius_m + altitude_m, 0, i, raan, 0, u);
}

OrbitState orbit_from_elements(double a, double e, double i, double raan, double w, double u) {
  // In the node frame (x to the ascending node, z along h): radius from the conic equation
  // at true anomaly u - w, velocity sqrt(mu/p) (-(sin u + e sin w), cos u + e cos w).
  const double p = a * (1 - e * e);
  const double r = p / (1 + e * std::cos(u - w));
  const double k = std::sqrt(kEarthMu_m3ps2 / p);
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(i, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  OrbitState s;
  s.r_E_m = R * Eigen::Vector3d(r * std::cos(u), r * std::sin(u), 0);
  s.v_E_mps = R * Eigen::Vector3d(-k * (std::sin(u) + e * std::sin(w)), k * (std::cos(u) + e * std::cos(w)), 0);
  return s;
}

double raan_of(const OrbitState& s) {
  const Eigen::Vector3d h = angular_momentum(s);
  // The node line is z x h.
  return std::atan2(h.x(), -h.y());
}

}  // namespace avt
