// The chaser's reaction-wheel attitude loop in the Bullet world (no render) against analytic
// answers: the error's rotation vector, the slew's time against the torque- and rate-limited
// bang-bang bound, and the two bounds at every substep.
#include "engine/physics/attitude_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/physics/physics_world.h"

namespace avt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(AttitudeError, IsTheShortestRotationVectorInB) {
  const Eigen::Quaterniond q_I_B(Eigen::AngleAxisd(40 * kDeg, Eigen::Vector3d::UnitZ()));
  // 30 deg further about x of B.
  const Eigen::Quaterniond target = q_I_B * Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitX());
  EXPECT_LT((attitude_error_B(q_I_B, target) - Eigen::Vector3d(30 * kDeg, 0, 0)).norm(), 1e-12);
  // 350 deg one way is 10 deg the other.
  const Eigen::Quaterniond far = q_I_B * Eigen::AngleAxisd(350 * kDeg, Eigen::Vector3d::UnitY());
  EXPECT_LT((attitude_error_B(q_I_B, far) - Eigen::Vector3d(0, -10 * kDeg, 0)).norm(), 1e-12);
  EXPECT_EQ(attitude_error_B(q_I_B, q_I_B), Eigen::Vector3d::Zero());
}

TEST(AttitudeLimits, BoxInertiaFromMassAndEdges) {
  ChaserSpec chaser;
  chaser.mass_kg = 120;
  chaser.size_m = {1, 2, 3};
  const AttitudeLimits box = AttitudeLimits::from_chaser(chaser);
  EXPECT_NEAR(box.inertia_kgm2.x(), 120 * (4 + 9) / 12.0, 1e-12);
  EXPECT_NEAR(box.inertia_kgm2.y(), 120 * (1 + 9) / 12.0, 1e-12);
  EXPECT_NEAR(box.inertia_kgm2.z(), 120 * (1 + 4) / 12.0, 1e-12);
  chaser.inertia_kgm2 = {5, 6, 7};
  EXPECT_EQ(AttitudeLimits::from_chaser(chaser).inertia_kgm2, Eigen::Vector3d(5, 6, 7));
  EXPECT_NEAR(AttitudeLimits::from_chaser(chaser).max_rate_radps, chaser.max_body_rate_degps * kDeg, 1e-15);
}

// A controlled chaser with isotropic inertia J, alone in the world, slewed one substep at a
// time so every substep's rate and torque can be read.
struct Slew {
  ChaserSpec chaser;
  double h_s = 0.01;
  explicit Slew(double J_kgm2) {
    chaser.attitude = AttitudeMode::Controlled;
    chaser.inertia_kgm2 = Eigen::Vector3d::Constant(J_kgm2);
  }
  // Seconds until the error stays below `tolerance_rad` (checked to the end of `limit_s`).
  // Also records the largest rate |w| and per-axis torque J |dw| / h seen.
  double run(const Eigen::Quaterniond& target, double limit_s, double tolerance_rad) {
    PhysicsWorld world(chaser, {});
    world.reset(BodyState{}, {});
    Actuation actuation;
    actuation.q_I_B_target = target;
    const AttitudeLimits limits = AttitudeLimits::from_chaser(chaser);
    double settled_s = -1;
    const int steps = static_cast<int>(std::lround(limit_s / h_s));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector3d w0 = world.chaser_state().w_I_radps;
      world.advance(actuation, h_s, h_s);
      const BodyState s = world.chaser_state();
      max_rate_radps = std::max(max_rate_radps, s.w_I_radps.norm());
      max_torque_nm = std::max(max_torque_nm, (limits.inertia_kgm2.x() * (s.w_I_radps - w0) / h_s).cwiseAbs().maxCoeff());
      const double error_rad = attitude_error_B(s.q_I_body, target).norm();
      if (error_rad >= tolerance_rad) settled_s = -1;
      else if (settled_s < 0) settled_s = k * h_s;
    }
    return settled_s;
  }
  double max_rate_radps = 0;
  double max_torque_nm = 0;
};

// The torque- and rate-limited rest-to-rest slew's least time: accelerate at tau/J to w_max,
// coast, brake (or a triangle, when the angle is too short to reach w_max).
double bang_bang_s(double theta_rad, double J, double tau, double w_max) {
  const double a = tau / J;
  if (theta_rad <= w_max * w_max / a) return 2 * std::sqrt(theta_rad / a);
  return theta_rad / w_max + w_max / a;
}

// The unsaturated critically damped PD (zeta = 1) from phi0 at the rate -w_n phi0 / 2 (as the
// cascade enters its linear band at w_max): phi(t) = phi0 (1 + w_n t / 2) exp(-w_n t). The
// time it takes to fall to `tolerance`, by bisection.
double linear_tail_s(double phi0, double w_n, double tolerance) {
  double lo = 0, hi = 100 / w_n;
  for (int i = 0; i < 200; ++i) {
    const double t = (lo + hi) / 2;
    (phi0 * (1 + w_n * t / 2) * std::exp(-w_n * t) > tolerance ? lo : hi) = t;
  }
  return hi;
}

TEST(AttitudeController, LargeSlewTakesTheBangBangTimePlusTheLinearTail) {
  Slew slew(20.0);
  const double theta = 60 * kDeg, tol = 0.5 * kDeg;
  const double tau = slew.chaser.max_wheel_torque_nm, w_max = slew.chaser.max_body_rate_degps * kDeg;
  const double w_n = slew.chaser.attitude_bandwidth_radps;
  const double t = slew.run(Eigen::Quaterniond(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY())), 40, tol);
  ASSERT_GT(t, 0) << "never settled";
  // Never faster than the time-optimal slew under the same limits.
  const double least_s = bang_bang_s(theta, 20.0, tau, w_max);
  EXPECT_GE(t, least_s);
  // Accelerate at tau / J to w_max, coast at w_max down to phi0 = 2 zeta w_max / w_n, then the
  // linear PD tail; the inner loop's first-order lag (1 / (2 zeta w_n)) costs at most one more
  // of its time constants.
  const double t_acc = w_max * 20.0 / tau, phi0 = 2 * w_max / w_n;
  const double predicted_s = t_acc + (theta - w_max * t_acc / 2 - phi0) / w_max + linear_tail_s(phi0, w_n, tol);
  EXPECT_NEAR(t, predicted_s, 1 / (2 * w_n)) << "least " << least_s;
  EXPECT_LE(slew.max_rate_radps, w_max * (1 + 1e-5));
  EXPECT_GT(slew.max_rate_radps, w_max * 0.99);  // it does cruise at the bound
  EXPECT_LE(slew.max_torque_nm, tau * (1 + 1e-4));
  EXPECT_GT(slew.max_torque_nm, tau * 0.99);  // and accelerates at it
}

TEST(AttitudeController, BoundsHoldOnEveryAxisAndTightLimits) {
  // A skewed 150 deg slew with a low rate bound and a weak wheel: both bounds at every substep.
  Slew slew(8.0);
  slew.chaser.max_wheel_torque_nm = 0.05;
  slew.chaser.max_body_rate_degps = 2.0;
  slew.chaser.attitude_bandwidth_radps = 3.0;
  slew.chaser.attitude_damping = 0.7;
  const Eigen::Quaterniond target(Eigen::AngleAxisd(150 * kDeg, Eigen::Vector3d(1, -2, 0.5).normalized()));
  slew.run(target, 20, 0.5 * kDeg);
  EXPECT_LE(slew.max_rate_radps, 2.0 * kDeg * (1 + 1e-5));
  EXPECT_LE(slew.max_torque_nm, 0.05 * (1 + 1e-4));
}

TEST(AttitudeController, FixedChaserNeverTurns) {
  ChaserSpec chaser;  // attitude fixed
  PhysicsWorld world(chaser, {});
  world.reset(BodyState{}, {});
  Actuation actuation;
  actuation.q_I_B_target = Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()));
  world.advance(actuation, 5.0, 0.01);
  EXPECT_EQ(world.chaser_state().q_I_body.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(world.chaser_state().w_I_radps, Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace avt
