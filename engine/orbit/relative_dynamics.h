#pragma once
// The bodies' translation relative to a reference orbit, in double precision beside Bullet
// (docs/orbit.md). The scene's I frame is the reference point's LVLH frame L, turned by the
// boresight (R_L_I) so that the chaser's camera, B = I at reset, looks along it; the chaser
// starts at I's origin. Bullet's btScalar is single precision, so the orbital part of the
// motion is integrated here and Bullet keeps what it owns (actuation, contacts):
//   hcw:      each body's relative state in L, moved by the exact HCW transition over h;
//   two_body: each body and the reference point in E, moved by RK4 in the Earth's field (+ J2),
//             and seen in the reference LVLH frame (Coriolis, centrifugal and Euler terms are
//             the frame's own rotation, exact).
#include <cstddef>
#include <vector>

#include "engine/orbit/lvlh.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// Rotates I coordinates into L for a boresight (a constant, proper rotation).
Eigen::Matrix3d R_L_I(Boresight boresight);
// m, the reference orbit's semi-major axis.
double reference_semi_major_axis_m(const OrbitSpec& orbit);
// rad/s, its mean motion n (what the orbital motion presets use, under any model).
double reference_mean_motion(const OrbitSpec& orbit);
// The reference point's state in E at t = 0, from the orbit block's elements.
OrbitState reference_orbit_start(const OrbitSpec& orbit);

// The orbital part of an episode's state; empty under model free.
struct OrbitalState {
  OrbitState reference;                  // reference point in E (two_body)
  std::vector<RelativeState> bodies_L;   // hcw: per body (chaser first), p (m) and v (m/s) in L
  std::vector<OrbitState> bodies_E;      // two_body: per body (chaser first), in E
};

// The reference point in E at episode time time_s: hcw's circular orbit at argument of
// latitude u0 + n t (the state does not carry it), two_body's integrated `state.reference`.
OrbitState reference_state_at(const OrbitSpec& orbit, const OrbitalState& state, double time_s);

class RelativeDynamics {
 public:
  explicit RelativeDynamics(const OrbitSpec& orbit = {});
  bool active() const { return model_ != OrbitModel::Free; }

  // The orbital state of bodies at these relative states in I at t = 0.
  OrbitalState start(const std::vector<RelativeState>& bodies_I) const;
  // Replaces body k's translation by `body_I` (a placement).
  void set_body(OrbitalState& state, std::size_t k, const RelativeState& body_I) const;
  // Moves every body on its natural (force-free) path for h_s seconds.
  void propagate(OrbitalState& state, double h_s) const;
  // Adds what Bullet did to body k beside the natural motion: dp (m) and dv (m/s) in I.
  void add_change(OrbitalState& state, std::size_t k, const Eigen::Vector3d& dp_I_m, const Eigen::Vector3d& dv_I_mps) const;
  // Body k's position (m) and velocity (m/s, rate in L) in I.
  RelativeState body_I(const OrbitalState& state, std::size_t k) const;
  std::size_t body_count(const OrbitalState& state) const;

 private:
  OrbitModel model_;
  bool j2_;
  Eigen::Matrix3d R_L_I_;
  double n_radps_;
  OrbitState reference_start_;
};

}  // namespace avt
