#include "engine/orbit/lvlh.h"

#include <Eigen/Geometry>

namespace avt {

Eigen::Matrix3d R_E_L(const OrbitState& s) {
  const Eigen::Vector3d x = s.r_E_m.normalized();
  const Eigen::Vector3d z = s.r_E_m.cross(s.v_E_mps).normalized();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

Eigen::Vector3d w_L_radps(const OrbitState& s) {
  return {0, 0, angular_momentum(s).norm() / s.r_E_m.squaredNorm()};
}

RelativeState relative_state(const OrbitState& reference, const OrbitState& body) {
  const Eigen::Matrix3d R_L_E = R_E_L(reference).transpose();
  const Eigen::Vector3d w_L = w_L_radps(reference);
  RelativeState rel;
  rel.p_L_m = R_L_E * (body.r_E_m - reference.r_E_m);
  // Transport theorem: the rate seen in L is the inertial rate less w x p.
  rel.v_L_mps = R_L_E * (body.v_E_mps - reference.v_E_mps) - w_L.cross(rel.p_L_m);
  return rel;
}

OrbitState absolute_state(const OrbitState& reference, const RelativeState& rel) {
  const Eigen::Matrix3d R = R_E_L(reference);
  const Eigen::Vector3d w_L = w_L_radps(reference);
  OrbitState body;
  body.r_E_m = reference.r_E_m + R * rel.p_L_m;
  body.v_E_mps = reference.v_E_mps + R * (rel.v_L_mps + w_L.cross(rel.p_L_m));
  return body;
}

}  // namespace avt
