#include "engine/physics/physics_world.h"

#include <gtest/gtest.h>

#include "engine/io/mesh_loader.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

constexpr double kSubstep = 0.01;  // s, the default 10 substeps per 0.1 s period

TargetModel box_model(bool tumble) {
  const MeshData box = load_mesh(testing::testdata("box.obj"), 1.0);
  TargetModel model;
  model.mass = compute_mass_properties(box, 100.0);
  model.tumble = tumble;
  for (const auto& p : box.positions) model.hull_points_T.push_back(p - model.mass.com_M.cast<float>());
  return model;
}

// Chaser far from the target so they never touch.
BodyState far_target(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  BodyState s;
  s.p_I_m = {0, 0, 50};
  s.v_I_mps = v;
  s.w_I_radps = w;
  return s;
}

TEST(PhysicsWorld, TargetKeepsMomentumWithoutForces) {
  PhysicsWorld world(ChaserSpec{}, {box_model(false)});
  const Eigen::Vector3d v(0.3, -0.2, 0.1), w(0.05, 0.2, -0.1);
  world.reset(BodyState{}, {far_target(v, w)});
  for (int step = 0; step < 100; ++step) world.advance(Actuation{}, 0.1, kSubstep);
  const BodyState s = world.target_state(0);
  // Paper Eq. 2: constant linear and angular velocity, straight-line motion (Debian's Bullet
  // is single precision: 1000 substeps at 50 m accumulate about 1e-5 relative error).
  EXPECT_NEAR((s.p_I_m - (Eigen::Vector3d(0, 0, 50) + v * 10.0)).norm(), 0, 1e-3);
  EXPECT_NEAR((s.v_I_mps - v).norm(), 0, 1e-6);
  EXPECT_NEAR((s.w_I_radps - w).norm(), 0, 1e-6);
}

TEST(PhysicsWorld, TumblingConservesAngularMomentumAndEnergy) {
  PhysicsWorld world(ChaserSpec{}, {box_model(true)});
  // rad/s, off every principal axis; |w| ~ 30 deg/s, three times the default spin bound.
  // Bullet's implicit gyroscopic step dissipates about (|w| h)^2 per step, hence the tolerance.
  const Eigen::Vector3d w0(0.15, 0.5, 0.1);
  world.reset(BodyState{}, {far_target(Eigen::Vector3d::Zero(), w0)});
  const MassProperties& m = world.target_model(0).mass;
  const auto momentum_and_energy = [&](const BodyState& s) {
    // I in I = R_I_T I_T R_I_T^T, with T sharing the mesh axes.
    const Eigen::Matrix3d R = s.q_I_body.toRotationMatrix();
    const Eigen::Matrix3d inertia_I = R * m.inertia_M * R.transpose();
    const Eigen::Vector3d L = inertia_I * s.w_I_radps;
    return std::make_pair(L, 0.5 * s.w_I_radps.dot(L));
  };
  const auto [L0, E0] = momentum_and_energy(world.target_state(0));
  Eigen::Vector3d w_min = w0, w_max = w0;
  for (int step = 0; step < 300; ++step) {
    world.advance(Actuation{}, 0.1, kSubstep);
    const BodyState s = world.target_state(0);
    const auto [L, E] = momentum_and_energy(s);
    ASSERT_LT((L - L0).norm() / L0.norm(), 0.01) << "step " << step;
    ASSERT_LT(std::abs(E - E0) / E0, 0.02) << "step " << step;  // measured: 1.0 % after 30 s
    w_min = w_min.cwiseMin(s.w_I_radps);
    w_max = w_max.cwiseMax(s.w_I_radps);
  }
  // Torque-free precession: the angular velocity in I really changes.
  EXPECT_GT((w_max - w_min).norm(), 0.05);
}

TEST(PhysicsWorld, ForceModeGivesAccelerationFOverM) {
  PhysicsWorld world(ChaserSpec{}, {box_model(false)});
  world.reset(BodyState{}, {far_target(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero())});
  Actuation push;
  push.mode = ActuatorMode::Force;
  push.value_I = {20, -10, 30};
  for (int step = 0; step < 10; ++step) world.advance(push, 0.1, kSubstep);
  const Eigen::Vector3d a = push.value_I / 113.9;
  const BodyState s = world.chaser_state();
  EXPECT_NEAR((s.v_I_mps - a * 1.0).norm(), 0, 1e-5);
  // Semi-implicit Euler: x = a t^2 / 2 + a h t / 2 exactly for constant a.
  EXPECT_NEAR((s.p_I_m - a * (0.5 + 0.5 * kSubstep)).norm(), 0, 1e-5);
}

TEST(PhysicsWorld, ReportsChaserTargetContact) {
  PhysicsWorld world(ChaserSpec{}, {box_model(false)});
  BodyState target;
  target.p_I_m = {0, 0, 3};
  target.v_I_mps = {0, 0, -2};  // flies into the chaser
  world.reset(BodyState{}, {target});
  bool touched = false;
  for (int step = 0; step < 20 && !touched; ++step) touched = world.advance(Actuation{}, 0.1, kSubstep);
  EXPECT_TRUE(touched);
}

}  // namespace
}  // namespace avt
