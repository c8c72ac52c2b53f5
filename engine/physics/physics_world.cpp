#include "engine/physics/physics_world.h"

#include <btBulletDynamicsCommon.h>

#include <cassert>
#include <cmath>

namespace avt {

namespace {

// Debian's Bullet is built with single-precision btScalar.
btVector3 bt(const Eigen::Vector3d& v) {
  return {static_cast<btScalar>(v.x()), static_cast<btScalar>(v.y()), static_cast<btScalar>(v.z())};
}
Eigen::Vector3d eigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt(const Eigen::Quaterniond& q) {
  return {static_cast<btScalar>(q.x()), static_cast<btScalar>(q.y()), static_cast<btScalar>(q.z()),
          static_cast<btScalar>(q.w())};
}
Eigen::Quaterniond eigen(const btQuaternion& q) { return {q.w(), q.x(), q.y(), q.z()}; }

// Bodies never sleep: a drifting target must keep drifting however slowly it moves.
void configure_free_floating(btRigidBody& body) {
  body.setActivationState(DISABLE_DEACTIVATION);
  body.setDamping(0, 0);
  body.setFriction(0.5);
  body.setRestitution(0.2);
}

}  // namespace

// Everything Bullet owns, in declaration order so destruction runs in reverse.
struct PhysicsWorld::Bullet {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btSequentialImpulseConstraintSolver> solver;
  std::unique_ptr<btDiscreteDynamicsWorld> world;
  std::unique_ptr<btBoxShape> chaser_shape;
  std::vector<std::unique_ptr<btConvexHullShape>> target_shapes;
  std::unique_ptr<btDefaultMotionState> chaser_motion;
  std::unique_ptr<btRigidBody> chaser;
  std::vector<std::unique_ptr<btDefaultMotionState>> target_motions;
  std::vector<std::unique_ptr<btRigidBody>> targets;
  std::vector<Eigen::Quaterniond> q_T_P;  // principal frame P in T, per target
  // Per body (chaser first) before an orbital substep: what Bullet held (m, m/s in I).
  std::vector<Eigen::Vector3d> p_before_I, v_before_I;

  // Body k of the orbital state: the chaser, then the targets.
  btRigidBody& body(std::size_t k) { return k == 0 ? *chaser : *targets[k - 1]; }

  // Bodies must leave the world before the world (or they) are destroyed.
  void remove_bodies() {
    if (!world) return;
    for (auto& body : targets) world->removeRigidBody(body.get());
    if (chaser) world->removeRigidBody(chaser.get());
    targets.clear();
    target_motions.clear();
    chaser.reset();
    chaser_motion.reset();
  }
  ~Bullet() { remove_bodies(); }
};

PhysicsWorld::PhysicsWorld(const ChaserSpec& chaser, std::vector<TargetModel> targets, const OrbitSpec& orbit)
    : chaser_spec_(chaser),
      attitude_(AttitudeLimits::from_chaser(chaser)),
      targets_(std::move(targets)), dynamics_(orbit), bullet_(std::make_unique<Bullet>()) {
  bullet_->chaser_shape = std::make_unique<btBoxShape>(bt(chaser.size_m / 2));
  // Shapes are built once per physics world (one per step scratch); bodies are rebuilt per
  // episode and on every restore.
  for (const TargetModel& target : targets_) {
    auto shape = std::make_unique<btConvexHullShape>();
    const Eigen::Matrix3d R_P_T = target.mass.R_M_P.transpose();
    for (const Eigen::Vector3f& p_T : target.hull_points_T)
      shape->addPoint(bt(R_P_T * p_T.cast<double>()), false);
    shape->recalcLocalAabb();
    shape->optimizeConvexHull();
    bullet_->target_shapes.push_back(std::move(shape));
    bullet_->q_T_P.emplace_back(target.mass.R_M_P);
  }
}

PhysicsWorld::~PhysicsWorld() = default;

namespace {

// A body's transform and velocities with exactly Bullet's bits.
ExactBodyState exact_state(const btRigidBody& body) {
  ExactBodyState s;
  const btMatrix3x3& R = body.getCenterOfMassTransform().getBasis();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.R_I_P(r, c) = R[r][c];
  s.p_I_m = eigen(body.getCenterOfMassPosition());
  s.v_I_mps = eigen(body.getLinearVelocity());
  s.w_I_radps = eigen(body.getAngularVelocity());
  return s;
}

btTransform bt_transform(const ExactBodyState& s) {
  const Eigen::Matrix3d& R = s.R_I_P;
  const btMatrix3x3 basis(static_cast<btScalar>(R(0, 0)), static_cast<btScalar>(R(0, 1)), static_cast<btScalar>(R(0, 2)),
                          static_cast<btScalar>(R(1, 0)), static_cast<btScalar>(R(1, 1)), static_cast<btScalar>(R(1, 2)),
                          static_cast<btScalar>(R(2, 0)), static_cast<btScalar>(R(2, 1)), static_cast<btScalar>(R(2, 2)));
  return btTransform(basis, bt(s.p_I_m));
}

// The exact state Bullet would hold for a body placed with this quaternion pose: the basis
// comes from the single-precision quaternion, as btTransform(q, p) builds it.
ExactBodyState exact_from_pose(const Eigen::Quaterniond& q_I_P, const BodyState& s) {
  const btTransform transform(bt(q_I_P), bt(s.p_I_m));
  ExactBodyState e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e.R_I_P(r, c) = transform.getBasis()[r][c];
  e.p_I_m = eigen(transform.getOrigin());
  e.v_I_mps = eigen(bt(s.v_I_mps));
  e.w_I_radps = eigen(bt(s.w_I_radps));
  return e;
}

}  // namespace

void PhysicsWorld::reset(const BodyState& chaser, const std::vector<BodyState>& targets) {
  assert(targets.size() == targets_.size());
  PhysicsState state;
  state.chaser = exact_from_pose(chaser.q_I_body, chaser);
  state.chaser.w_I_radps.setZero();  // the chaser does not rotate
  for (std::size_t i = 0; i < targets.size(); ++i)
    state.targets.push_back(exact_from_pose(targets[i].q_I_body * bullet_->q_T_P[i], targets[i]));
  rebuild(state);
  if (!dynamics_.active()) return;
  // The double-precision translations start from the unrounded states.
  std::vector<RelativeState> bodies_I = {{chaser.p_I_m, Eigen::Vector3d::Zero()}};
  for (const BodyState& t : targets) bodies_I.push_back({t.p_I_m, t.v_I_mps});
  orbital_ = dynamics_.start(bodies_I);
  write_orbital_state();
}

void PhysicsWorld::restore(const PhysicsState& state) {
  assert(state.targets.size() == targets_.size());
  rebuild(state);
  if (dynamics_.active()) orbital_ = state.orbit;
}

PhysicsState PhysicsWorld::state() const {
  PhysicsState s;
  read_state(s);
  return s;
}

void PhysicsWorld::read_state(PhysicsState& out) const {
  assert(bullet_->chaser && "reset() must run before state()");
  out.chaser = exact_state(*bullet_->chaser);
  out.targets.resize(bullet_->targets.size());
  for (std::size_t i = 0; i < bullet_->targets.size(); ++i) out.targets[i] = exact_state(*bullet_->targets[i]);
  if (dynamics_.active()) out.orbit = orbital_;
}

void PhysicsWorld::set_target(std::size_t i, const BodyState& target) {
  PhysicsState s = state();
  s.targets.at(i) = exact_from_pose(target.q_I_body * bullet_->q_T_P[i], target);
  rebuild(s);
  if (!dynamics_.active()) return;
  dynamics_.set_body(orbital_, i + 1, {target.p_I_m, target.v_I_mps});
  write_orbital_state();
}

void PhysicsWorld::write_orbital_state() {
  for (std::size_t k = 0; k < dynamics_.body_count(orbital_); ++k) {
    btRigidBody& body = bullet_->body(k);
    const RelativeState s = dynamics_.body_I(orbital_, k);
    btTransform pose = body.getCenterOfMassTransform();
    pose.setOrigin(bt(s.p_L_m));
    body.setCenterOfMassTransform(pose);
    body.setLinearVelocity(bt(s.v_L_mps));
  }
}

bool PhysicsWorld::orbital_substep(const Actuation& actuation, double elapsed, double h, AdvanceResult& result) {
  Bullet& b = *bullet_;
  const std::size_t count = dynamics_.body_count(orbital_);
  b.p_before_I.resize(count);
  b.v_before_I.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    b.p_before_I[k] = eigen(b.body(k).getCenterOfMassPosition());
    b.v_before_I[k] = eigen(b.body(k).getLinearVelocity());
  }
  result.delta_v_mps += apply_actuation(actuation, elapsed);
  if (actuation.mode == ActuatorMode::Force) result.delta_v_mps += actuation.value_I.norm() / chaser_spec_.mass_kg * h;
  apply_wheel_torque(actuation, h);
  b.world->stepSimulation(h, 0);
  // The natural motion in double; Bullet's part is its change of velocity (actuation,
  // contact impulses), which moves the body by dv h as its semi-implicit step does. While a
  // body touches another its displacement is Bullet's (penetration recovery moves positions).
  dynamics_.propagate(orbital_, h);
  for (std::size_t k = 0; k < count; ++k) {
    const btRigidBody& body = b.body(k);
    const Eigen::Vector3d dv = eigen(body.getLinearVelocity()) - b.v_before_I[k];
    const Eigen::Vector3d dp = touches(body) ? eigen(body.getCenterOfMassPosition()) - b.p_before_I[k] - b.v_before_I[k] * h
                                             : Eigen::Vector3d(dv * h);
    dynamics_.add_change(orbital_, k, dp, dv);
  }
  write_orbital_state();
  return touches(*b.chaser);
}

void PhysicsWorld::rebuild(const PhysicsState& state) {
  Bullet& b = *bullet_;
  b.remove_bodies();
  // A fresh broadphase, solver and world: no cached pairs or solver seeds leak across episodes.
  b.world.reset();
  b.broadphase = std::make_unique<btDbvtBroadphase>();
  b.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  b.world = std::make_unique<btDiscreteDynamicsWorld>(&b.dispatcher, b.broadphase.get(),
                                                      b.solver.get(), &b.configuration);
  b.world->setGravity(btVector3(0, 0, 0));

  // Chaser: a box that translates only (paper §II-A), unless its wheels control its attitude.
  const bool turns = chaser_spec_.attitude == AttitudeMode::Controlled;
  btVector3 chaser_inertia;
  b.chaser_shape->calculateLocalInertia(chaser_spec_.mass_kg, chaser_inertia);
  if (turns) chaser_inertia = bt(attitude_.inertia_kgm2);
  b.chaser_motion = std::make_unique<btDefaultMotionState>(bt_transform(state.chaser));
  b.chaser = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
      chaser_spec_.mass_kg, b.chaser_motion.get(), b.chaser_shape.get(), chaser_inertia));
  configure_free_floating(*b.chaser);
  b.chaser->setLinearVelocity(bt(state.chaser.v_I_mps));
  if (turns) {
    // J dw/dt = tau: the wheels' controller cancels the gyroscopic term (attitude_controller.h).
    b.chaser->setFlags(0);
    b.chaser->setAngularVelocity(bt(state.chaser.w_I_radps));
  } else {
    b.chaser->setAngularFactor(0);
  }
  b.world->addRigidBody(b.chaser.get());

  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const TargetModel& model = targets_[i];
    b.target_motions.push_back(std::make_unique<btDefaultMotionState>(bt_transform(state.targets[i])));
    btRigidBody::btRigidBodyConstructionInfo info(model.mass.mass_kg, b.target_motions.back().get(),
                                                  b.target_shapes[i].get(),
                                                  bt(model.mass.principal_kgm2));
    auto body = std::make_unique<btRigidBody>(info);
    configure_free_floating(*body);
    // Without gyroscopic terms Bullet keeps w constant (paper Eq. 2); with them the body
    // precesses torque-free with its true inertia.
    body->setFlags(model.tumble ? BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY : 0);
    body->setLinearVelocity(bt(state.targets[i].v_I_mps));
    body->setAngularVelocity(bt(state.targets[i].w_I_radps));
    b.world->addRigidBody(body.get());
    b.targets.push_back(std::move(body));
  }
}

void PhysicsWorld::apply_wheel_torque(const Actuation& actuation, double h_s) {
  if (!actuation.q_I_B_target || chaser_spec_.attitude != AttitudeMode::Controlled) return;
  btRigidBody& chaser = *bullet_->chaser;
  const Eigen::Quaterniond q_I_B = eigen(chaser.getOrientation()).normalized();
  const Eigen::Vector3d w_B = q_I_B.conjugate() * eigen(chaser.getAngularVelocity());
  const Eigen::Vector3d tau_B = attitude_torque_B(attitude_, q_I_B, w_B, *actuation.q_I_B_target, h_s);
  chaser.applyTorque(bt(q_I_B * tau_B));
}

double PhysicsWorld::set_chaser_velocity(const Eigen::Vector3d& v_I_mps) {
  btRigidBody& chaser = *bullet_->chaser;
  const double delta_v_mps = (v_I_mps - eigen(chaser.getLinearVelocity())).norm();
  chaser.setLinearVelocity(bt(v_I_mps));
  return delta_v_mps;
}

double PhysicsWorld::apply_actuation(const Actuation& actuation, double elapsed_s) {
  // Pushes first: Bullet clears every body's forces after each substep.
  for (std::size_t i = 0; i < actuation.target_force_I_N.size() && i < bullet_->targets.size(); ++i)
    if (!actuation.target_force_I_N[i].isZero()) {
      bullet_->targets[i]->activate(true);
      bullet_->targets[i]->applyCentralForce(bt(actuation.target_force_I_N[i]));
    }
  switch (actuation.mode) {
    case ActuatorMode::Force:
      bullet_->chaser->applyCentralForce(bt(actuation.value_I));
      return 0;
    case ActuatorMode::Velocity:
      return set_chaser_velocity(actuation.value_I);
    case ActuatorMode::Position:
      // The low-level servo moves for its nominal period, then holds still.
      return set_chaser_velocity(elapsed_s < actuation.active_s - 1e-12 ? actuation.value_I : Eigen::Vector3d::Zero());
  }
  return 0;
}

AdvanceResult PhysicsWorld::advance(const Actuation& actuation, double duration_s, double substep_s) {
  assert(bullet_->world && "reset() must run before advance()");
  AdvanceResult result;
  double elapsed = 0;
  while (duration_s - elapsed > 1e-9) {
    const double h = std::min(substep_s, duration_s - elapsed);
    if (dynamics_.active()) {
      result.contact = orbital_substep(actuation, elapsed, h, result) || result.contact;
      elapsed += h;
      continue;
    }
    result.delta_v_mps += apply_actuation(actuation, elapsed);
    if (actuation.mode == ActuatorMode::Force) result.delta_v_mps += actuation.value_I.norm() / chaser_spec_.mass_kg * h;
    apply_wheel_torque(actuation, h);
    // maxSubSteps = 0: Bullet takes exactly one step of h, no interpolation.
    bullet_->world->stepSimulation(h, 0);
    elapsed += h;
    result.contact = result.contact || chaser_touches_target();
  }
  // The position servo has arrived: it holds the chaser still until the next command.
  if (actuation.mode == ActuatorMode::Position && elapsed >= actuation.active_s - 1e-9) {
    result.delta_v_mps += set_chaser_velocity(Eigen::Vector3d::Zero());
    if (dynamics_.active()) {
      // The servo's hold stops the double-precision chaser exactly.
      dynamics_.add_change(orbital_, 0, Eigen::Vector3d::Zero(), -dynamics_.body_I(orbital_, 0).v_L_mps);
      write_orbital_state();
    }
  }
  return result;
}

bool PhysicsWorld::chaser_touches_target() const { return touches(*bullet_->chaser); }

bool PhysicsWorld::touches(const btRigidBody& body) const {
  const btDispatcher& dispatcher = bullet_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold =
        const_cast<btDispatcher&>(dispatcher).getManifoldByIndexInternal(m);
    const bool involves_body = manifold->getBody0() == &body || manifold->getBody1() == &body;
    if (!involves_body) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      if (manifold->getContactPoint(c).getDistance() < 0.0) return true;
  }
  return false;
}

BodyState PhysicsWorld::chaser_state() const {
  const btRigidBody& body = *bullet_->chaser;
  BodyState s;
  s.p_I_m = eigen(body.getCenterOfMassPosition());
  s.q_I_body = eigen(body.getOrientation());
  s.v_I_mps = eigen(body.getLinearVelocity());
  s.w_I_radps = eigen(body.getAngularVelocity());
  return s;
}

BodyState PhysicsWorld::target_state(std::size_t i) const {
  const btRigidBody& body = *bullet_->targets.at(i);
  BodyState s;
  s.p_I_m = eigen(body.getCenterOfMassPosition());
  s.q_I_body = (eigen(body.getOrientation()) * bullet_->q_T_P[i].conjugate()).normalized();
  s.v_I_mps = eigen(body.getLinearVelocity());
  s.w_I_radps = eigen(body.getAngularVelocity());
  return s;
}

}  // namespace avt
