#include "engine/physics/world.h"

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
struct World::Bullet {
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

World::World(const ChaserSpec& chaser, std::vector<TargetModel> targets)
    : chaser_spec_(chaser), targets_(std::move(targets)), bullet_(std::make_unique<Bullet>()) {
  bullet_->chaser_shape = std::make_unique<btBoxShape>(bt(chaser.size_m / 2));
  // Shapes are built once per compiled world; bodies are rebuilt per episode.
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

World::~World() = default;

void World::reset(const BodyState& chaser, const std::vector<BodyState>& targets) {
  assert(targets.size() == targets_.size());
  Bullet& b = *bullet_;
  b.remove_bodies();
  // A fresh broadphase, solver and world: no cached pairs or solver seeds leak across episodes.
  b.world.reset();
  b.broadphase = std::make_unique<btDbvtBroadphase>();
  b.solver = std::make_unique<btSequentialImpulseConstraintSolver>();
  b.world = std::make_unique<btDiscreteDynamicsWorld>(&b.dispatcher, b.broadphase.get(),
                                                      b.solver.get(), &b.configuration);
  b.world->setGravity(btVector3(0, 0, 0));

  // Chaser: a box that translates only (attitude control is out of scope, paper §II-A).
  btVector3 chaser_inertia;
  b.chaser_shape->calculateLocalInertia(chaser_spec_.mass_kg, chaser_inertia);
  b.chaser_motion = std::make_unique<btDefaultMotionState>(
      btTransform(bt(chaser.q_I_B), bt(chaser.p_I_m)));
  b.chaser = std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
      chaser_spec_.mass_kg, b.chaser_motion.get(), b.chaser_shape.get(), chaser_inertia));
  configure_free_floating(*b.chaser);
  b.chaser->setAngularFactor(0);
  b.chaser->setLinearVelocity(bt(chaser.v_I_mps));
  b.world->addRigidBody(b.chaser.get());

  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const TargetModel& model = targets_[i];
    const Eigen::Quaterniond q_I_P = targets[i].q_I_B * b.q_T_P[i];
    b.target_motions.push_back(std::make_unique<btDefaultMotionState>(
        btTransform(bt(q_I_P), bt(targets[i].p_I_m))));
    btRigidBody::btRigidBodyConstructionInfo info(model.mass.mass_kg, b.target_motions.back().get(),
                                                  b.target_shapes[i].get(),
                                                  bt(model.mass.principal_kgm2));
    auto body = std::make_unique<btRigidBody>(info);
    configure_free_floating(*body);
    // Without gyroscopic terms Bullet keeps w constant (paper Eq. 2); with them the body
    // precesses torque-free with its true inertia.
    body->setFlags(model.tumble ? BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY : 0);
    body->setLinearVelocity(bt(targets[i].v_I_mps));
    body->setAngularVelocity(bt(targets[i].w_I_radps));
    b.world->addRigidBody(body.get());
    b.targets.push_back(std::move(body));
  }
}

void World::apply_actuation(const Actuation& actuation, double elapsed_s) {
  btRigidBody& chaser = *bullet_->chaser;
  switch (actuation.mode) {
    case ActuatorMode::Force:
      chaser.applyCentralForce(bt(actuation.value_I));
      break;
    case ActuatorMode::Velocity:
      chaser.setLinearVelocity(bt(actuation.value_I));
      break;
    case ActuatorMode::Position:
      // The low-level servo moves for its nominal period, then holds still.
      chaser.setLinearVelocity(elapsed_s < actuation.active_s - 1e-12 ? bt(actuation.value_I)
                                                                       : btVector3(0, 0, 0));
      break;
  }
}

bool World::advance(const Actuation& actuation, double duration_s, double substep_s) {
  assert(bullet_->world && "reset() must run before advance()");
  bool contact = false;
  double elapsed = 0;
  while (duration_s - elapsed > 1e-9) {
    const double h = std::min(substep_s, duration_s - elapsed);
    apply_actuation(actuation, elapsed);
    // maxSubSteps = 0: Bullet takes exactly one step of h, no interpolation.
    bullet_->world->stepSimulation(h, 0);
    elapsed += h;
    contact = contact || chaser_touches_target();
  }
  // The position servo has arrived: it holds the chaser still until the next command.
  if (actuation.mode == ActuatorMode::Position && elapsed >= actuation.active_s - 1e-9)
    bullet_->chaser->setLinearVelocity(btVector3(0, 0, 0));
  return contact;
}

bool World::chaser_touches_target() const {
  const btDispatcher& dispatcher = bullet_->dispatcher;
  for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
    const btPersistentManifold* manifold =
        const_cast<btDispatcher&>(dispatcher).getManifoldByIndexInternal(m);
    const bool involves_chaser =
        manifold->getBody0() == bullet_->chaser.get() || manifold->getBody1() == bullet_->chaser.get();
    if (!involves_chaser) continue;
    for (int c = 0; c < manifold->getNumContacts(); ++c)
      if (manifold->getContactPoint(c).getDistance() < 0.0) return true;
  }
  return false;
}

BodyState World::chaser_state() const {
  const btRigidBody& body = *bullet_->chaser;
  BodyState s;
  s.p_I_m = eigen(body.getCenterOfMassPosition());
  s.q_I_B = eigen(body.getOrientation());
  s.v_I_mps = eigen(body.getLinearVelocity());
  s.w_I_radps = eigen(body.getAngularVelocity());
  return s;
}

BodyState World::target_state(std::size_t i) const {
  const btRigidBody& body = *bullet_->targets.at(i);
  BodyState s;
  s.p_I_m = eigen(body.getCenterOfMassPosition());
  s.q_I_B = (eigen(body.getOrientation()) * bullet_->q_T_P[i].conjugate()).normalized();
  s.v_I_mps = eigen(body.getLinearVelocity());
  s.w_I_radps = eigen(body.getAngularVelocity());
  return s;
}

}  // namespace avt
