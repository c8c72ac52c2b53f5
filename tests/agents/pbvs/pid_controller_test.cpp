#include "agents/pbvs/pid_controller.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

PidGains gains(double kp, double ki, double kd) {
  PidGains g;
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  g.output_limit = 50;
  g.integral_limit = 10;
  return g;
}

TEST(PidController, TargetFartherThanRStarCommandsPlusZ) {
  // error = p_C_T - r* > 0 along z: the chaser must move +z, so the command is +Kp * error.
  PidController pid(gains(20, 0, 0));
  const Eigen::Vector3d u = pid.update({0, 0, 2}, 0.1);
  EXPECT_DOUBLE_EQ(u.z(), 40);
  EXPECT_DOUBLE_EQ(pid.terms().p.z(), 40);
}

TEST(PidController, OutputIsSaturatedPerAxis) {
  PidController pid(gains(30, 0, 0));
  const Eigen::Vector3d u = pid.update({-3, 0.5, 10}, 0.1);
  EXPECT_EQ(u, Eigen::Vector3d(-50, 15, 50));
}

TEST(PidController, IntegralIsClampedAgainstWindup) {
  PidController pid(gains(0, 2, 0));
  for (int i = 0; i < 1000; ++i) pid.update({0, 0, 3}, 0.1);
  EXPECT_DOUBLE_EQ(pid.terms().i.z(), 10);  // integral_limit, not 2 * 300 m s
  // Windup would take hundreds of steps to unwind; the clamp lets it cross zero in a few.
  int steps = 0;
  while (pid.update({0, 0, -3}, 0.1).z() > 0) ++steps;
  EXPECT_LE(steps, 20);
}

TEST(PidController, DerivativeFollowsTheErrorRateAndStartsAtZero) {
  PidController pid(gains(0, 0, 100));
  EXPECT_DOUBLE_EQ(pid.update({0, 0, 1}, 0.1).z(), 0);       // no previous error yet
  EXPECT_NEAR(pid.update({0, 0, 1.02}, 0.1).z(), 20, 1e-9);  // 0.2 m/s * 100
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.update({0, 0, 5}, 0.1).z(), 0);
}

TEST(PidController, DerivativeFilterSmoothsASpike) {
  PidGains g = gains(0, 0, 100);
  g.derivative_filter_s = 0.3;
  PidController pid(g);
  pid.update({0, 0, 0}, 0.1);
  const double filtered = pid.update({0, 0, 0.05}, 0.1).z();  // raw rate 0.5 m/s -> 50
  EXPECT_NEAR(filtered, 50 * 0.1 / 0.4, 1e-9);
}

}  // namespace
}  // namespace avt
