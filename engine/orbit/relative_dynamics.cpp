#include "engine/orbit/relative_dynamics.h"

#include <cassert>
#include <numbers>

#include "engine/orbit/earth.h"
#include "engine/orbit/hcw.h"

namespace avt {

namespace {
constexpr double kRadPerDeg = std::numbers::pi / 180.0;
}  // namespace

Eigen::Matrix3d R_L_I(Boresight boresight) {
  // Columns: the axes of I in L (x_I = y_I x z_I, both proper rotations).
  Eigen::Matrix3d R;
  if (boresight == Boresight::VBar)
    R << 0, -1, 0,  //
        0, 0, 1,    //
        -1, 0, 0;
  else
    R << 0, 0, 1,  //
        0, -1, 0,  //
        1, 0, 0;
  return R;
}

double reference_semi_major_axis_m(const OrbitSpec& orbit) {
  return orbit.semi_major_axis_km > 0 ? orbit.semi_major_axis_km * 1e3 : kEarthRadius_m + orbit.altitude_km * 1e3;
}

double reference_mean_motion(const OrbitSpec& orbit) { return mean_motion(reference_semi_major_axis_m(orbit)); }

OrbitState reference_orbit_start(const OrbitSpec& orbit) {
  return orbit_from_elements(reference_semi_major_axis_m(orbit), orbit.eccentricity, orbit.inclination_deg * kRadPerDeg,
                             orbit.raan_deg * kRadPerDeg, orbit.argument_of_perigee_deg * kRadPerDeg,
                             orbit.argument_of_latitude_deg * kRadPerDeg);
}

OrbitState reference_state_at(const OrbitSpec& orbit, const OrbitalState& state, double time_s) {
  if (orbit.model == OrbitModel::TwoBody) return state.reference;
  const double u_rad = orbit.argument_of_latitude_deg * kRadPerDeg + reference_mean_motion(orbit) * time_s;
  return orbit_from_elements(reference_semi_major_axis_m(orbit), 0, orbit.inclination_deg * kRadPerDeg,
                             orbit.raan_deg * kRadPerDeg, 0, u_rad);
}

RelativeDynamics::RelativeDynamics(const OrbitSpec& orbit)
    : model_(orbit.model),
      j2_(orbit.j2),
      R_L_I_(R_L_I(orbit.boresight)),
      n_radps_(reference_mean_motion(orbit)),
      reference_start_(reference_orbit_start(orbit)) {}

OrbitalState RelativeDynamics::start(const std::vector<RelativeState>& bodies_I) const {
  OrbitalState state;
  state.reference = reference_start_;
  if (model_ == OrbitModel::Hcw) state.bodies_L.resize(bodies_I.size());
  if (model_ == OrbitModel::TwoBody) state.bodies_E.resize(bodies_I.size());
  for (std::size_t k = 0; k < bodies_I.size(); ++k) set_body(state, k, bodies_I[k]);
  return state;
}

void RelativeDynamics::set_body(OrbitalState& state, std::size_t k, const RelativeState& body_I) const {
  const RelativeState body_L{R_L_I_ * body_I.p_L_m, R_L_I_ * body_I.v_L_mps};
  if (model_ == OrbitModel::Hcw) state.bodies_L.at(k) = body_L;
  if (model_ == OrbitModel::TwoBody) state.bodies_E.at(k) = absolute_state(state.reference, body_L);
}

void RelativeDynamics::propagate(OrbitalState& state, double h) const {
  if (model_ == OrbitModel::Hcw) {
    // The closed-form transition is exact for any h, so no integration error accumulates.
    for (RelativeState& body : state.bodies_L) body = hcw_propagate(body, n_radps_, h);
  } else if (model_ == OrbitModel::TwoBody) {
    state.reference = rk4_step(state.reference, h, j2_);
    for (OrbitState& body : state.bodies_E) body = rk4_step(body, h, j2_);
  }
}

void RelativeDynamics::add_change(OrbitalState& state, std::size_t k, const Eigen::Vector3d& dp_I,
                                  const Eigen::Vector3d& dv_I) const {
  if (model_ == OrbitModel::Hcw) {
    state.bodies_L.at(k).p_L_m += R_L_I_ * dp_I;
    state.bodies_L.at(k).v_L_mps += R_L_I_ * dv_I;
  } else if (model_ == OrbitModel::TwoBody) {
    // A change of the rate seen in L is the same change of the inertial velocity.
    const Eigen::Matrix3d R_E_I = R_E_L(state.reference) * R_L_I_;
    state.bodies_E.at(k).r_E_m += R_E_I * dp_I;
    state.bodies_E.at(k).v_E_mps += R_E_I * dv_I;
  }
}

RelativeState RelativeDynamics::body_I(const OrbitalState& state, std::size_t k) const {
  RelativeState body_L;
  if (model_ == OrbitModel::Hcw) body_L = state.bodies_L.at(k);
  if (model_ == OrbitModel::TwoBody) body_L = relative_state(state.reference, state.bodies_E.at(k));
  const Eigen::Matrix3d R_I_L = R_L_I_.transpose();
  return {R_I_L * body_L.p_L_m, R_I_L * body_L.v_L_mps};
}

std::size_t RelativeDynamics::body_count(const OrbitalState& state) const {
  return model_ == OrbitModel::Hcw ? state.bodies_L.size() : state.bodies_E.size();
}

}  // namespace avt
