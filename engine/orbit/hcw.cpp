#include "engine/orbit/hcw.h"

#include <cmath>

namespace avt {

Eigen::Vector3d hcw_acceleration_L(const Eigen::Vector3d& p, const Eigen::Vector3d& v, double n) {
  return {3 * n * n * p.x() + 2 * n * v.y(), -2 * n * v.x(), -n * n * p.z()};
}

RelativeState hcw_propagate(const RelativeState& s, double n, double t) {
  // Vallado, Fundamentals of Astrodynamics, eq. 6-66 (x radial, y along-track, z normal).
  const double c = std::cos(n * t), sn = std::sin(n * t);
  const Eigen::Vector3d& p = s.p_L_m;
  const Eigen::Vector3d& v = s.v_L_mps;
  RelativeState out;
  out.p_L_m.x() = (4 - 3 * c) * p.x() + sn / n * v.x() + 2 / n * (1 - c) * v.y();
  out.p_L_m.y() = 6 * (sn - n * t) * p.x() + p.y() - 2 / n * (1 - c) * v.x() + (4 * sn - 3 * n * t) / n * v.y();
  out.p_L_m.z() = p.z() * c + v.z() / n * sn;
  out.v_L_mps.x() = 3 * n * sn * p.x() + c * v.x() + 2 * sn * v.y();
  out.v_L_mps.y() = -6 * n * (1 - c) * p.x() - 2 * sn * v.x() + (4 * c - 3) * v.y();
  out.v_L_mps.z() = -p.z() * n * sn + v.z() * c;
  return out;
}

RelativeState closed_ellipse_start(const Eigen::Vector3d& p_L_m, double n) {
  RelativeState s;
  s.p_L_m = p_L_m;
  s.v_L_mps = {0, -2 * n * p_L_m.x(), 0};
  return s;
}

}  // namespace avt
