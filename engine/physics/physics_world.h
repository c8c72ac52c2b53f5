#pragma once
// The compiled Bullet world: a free-floating chaser and free-floating targets, no gravity,
// no damping. Fixed substeps run inside each control period. Physics never renders.
// Under an orbit model (engine/orbit/relative_dynamics.h) each body's translation is also
// held in double precision: every substep moves it on its natural orbit, adds Bullet's own
// change of velocity (actuation, contacts) and writes it back to Bullet. Attitudes stay
// Bullet's, integrated in I as if I were inertial (docs/orbit.md).
#include <memory>
#include <optional>
#include <vector>

#include "engine/io/mesh_data.h"
#include "engine/orbit/relative_dynamics.h"
#include "engine/physics/attitude_controller.h"
#include "engine/physics/body_state.h"
#include "engine/physics/mass_properties.h"
#include "engine/scene/scene_spec.h"

class btRigidBody;
class btCollisionShape;
class btDiscreteDynamicsWorld;

namespace avt {

// What the chaser's actuator does during one period, already in I and saturated.
struct Actuation {
  ActuatorMode mode = ActuatorMode::Force;
  Eigen::Vector3d value_I = Eigen::Vector3d::Zero();  // N (force) or m/s (velocity, position)
  double active_s = 0;  // s the position servo moves before it holds; ignored otherwise
  // N in I, through each target's centre of mass for the whole period: a user's push (the
  // studio's Ctrl+drag, as MuJoCo's simulate perturbs bodies). Empty, or shorter than the
  // targets: no push on the rest.
  std::vector<Eigen::Vector3d> target_force_I_N;
  // The attitude the wheels turn the chaser towards all period (chaser.attitude controlled);
  // empty: no torque (a fixed chaser never turns).
  std::optional<Eigen::Quaterniond> q_I_B_target;
};

// What one advance did beside moving the bodies.
struct AdvanceResult {
  bool contact = false;       // the chaser touched a target during the interval
  // m/s, the chaser's delta-v spent on its actuation: the integral of |F|/m dt in force mode;
  // in velocity and position mode the sum of |v_set - v| of the low-level controller's
  // velocity changes, what an ideal impulsive thruster would spend to make them.
  double delta_v_mps = 0;
};

// A target's compiled physical model. The target frame T has the mesh axes and its origin
// at the centre of mass; Bullet's body frame is the principal frame P.
struct TargetModel {
  std::vector<Eigen::Vector3f> hull_points_T;  // m, collision hull points in T
  MassProperties mass;                         // from the mesh (frame M)
  bool tumble = false;                         // gyroscopic terms on (torque-free precession)
};

// A body's state exactly as Bullet holds it (rotation matrix of the principal frame P, not a
// quaternion), so that restoring it continues bit-identically. Values are Bullet's btScalar
// widened to double, which loses nothing.
struct ExactBodyState {
  Eigen::Matrix3d R_I_P = Eigen::Matrix3d::Identity();  // principal (Bullet body) frame P in I
  Eigen::Vector3d p_I_m = Eigen::Vector3d::Zero();      // m, centre of mass in I
  Eigen::Vector3d v_I_mps = Eigen::Vector3d::Zero();    // m/s, linear velocity in I
  Eigen::Vector3d w_I_radps = Eigen::Vector3d::Zero();  // rad/s, angular velocity in I
};

// Every body of the world: the physics part of an episode's state.
struct PhysicsState {
  ExactBodyState chaser;
  std::vector<ExactBodyState> targets;
  OrbitalState orbit;  // the translations in double precision (empty under model free)
};

class PhysicsWorld {
 public:
  PhysicsWorld(const ChaserSpec& chaser, std::vector<TargetModel> targets, const OrbitSpec& orbit = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Rebuilds the dynamics world with these states, so every episode starts bit-identical.
  // Target states use T as the body frame (q_I_body means q_I_T).
  void reset(const BodyState& chaser, const std::vector<BodyState>& targets);
  // Rebuilds the dynamics world from an exact state: stepping on from it gives the same bits
  // as stepping on from where it was taken, while no contact is in progress (Bullet's contact
  // manifolds and their warm-start impulses are not part of the state).
  void restore(const PhysicsState& state);
  PhysicsState state() const;
  // The same into `out`, reusing its storage: what the step calls every period.
  void read_state(PhysicsState& out) const;
  // Sets target i's state (body frame T), leaving every other body's bits as they are.
  void set_target(std::size_t i, const BodyState& target);
  // Advances `duration_s` in substeps of `substep_s` (the last one may be shorter).
  AdvanceResult advance(const Actuation& actuation, double duration_s, double substep_s);

  BodyState chaser_state() const;
  BodyState target_state(std::size_t i) const;  // body frame T
  std::size_t target_count() const { return targets_.size(); }
  const TargetModel& target_model(std::size_t i) const { return targets_[i]; }
  double chaser_mass_kg() const { return chaser_spec_.mass_kg; }
  // The attitude loop's bounds and the chaser's inertia (used when chaser.attitude is controlled).
  const AttitudeLimits& attitude_limits() const { return attitude_; }

 private:
  struct Bullet;  // the Bullet objects, owned with RAII in world.cpp
  bool chaser_touches_target() const;
  // The body is in contact (penetrating) with another.
  bool touches(const btRigidBody& body) const;
  // Returns the delta-v (m/s) that setting the chaser's velocity spends; force mode spends
  // over the substep instead (advance()).
  double apply_actuation(const Actuation& actuation, double elapsed_s);
  double set_chaser_velocity(const Eigen::Vector3d& v_I_mps);
  void rebuild(const PhysicsState& state);
  // One substep of h under the orbit model (advance()); returns the contact flag.
  bool orbital_substep(const Actuation& actuation, double elapsed_s, double h_s, AdvanceResult& result);
  // Writes the double-precision translations into Bullet.
  void write_orbital_state();

  // The wheels' torque towards the actuation's target attitude, for this substep.
  void apply_wheel_torque(const Actuation& actuation, double h_s);

  ChaserSpec chaser_spec_;
  AttitudeLimits attitude_;
  std::vector<TargetModel> targets_;
  RelativeDynamics dynamics_;
  OrbitalState orbital_;  // this world's translations in double (dynamics_.active())
  std::unique_ptr<Bullet> bullet_;
};

}  // namespace avt
