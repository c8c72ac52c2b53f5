#include "engine/orbit/hcw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/orbit/earth.h"

namespace avt {
namespace {

constexpr double kAltitude_m = 500e3;

// Integrates the HCW acceleration with RK4, as a body in the relative simulation would feel it.
RelativeState integrate_hcw(RelativeState s, double n, double duration_s, double dt_s) {
  const auto f = [n](const RelativeState& x) {
    RelativeState d;
    d.p_L_m = x.v_L_mps;
    d.v_L_mps = hcw_acceleration_L(x.p_L_m, x.v_L_mps, n);
    return d;
  };
  const auto add = [](const RelativeState& a, const RelativeState& d, double h) {
    return RelativeState{a.p_L_m + h * d.p_L_m, a.v_L_mps + h * d.v_L_mps};
  };
  const int steps = static_cast<int>(std::lround(duration_s / dt_s));
  for (int i = 0; i < steps; ++i) {
    const RelativeState k1 = f(s), k2 = f(add(s, k1, dt_s / 2)), k3 = f(add(s, k2, dt_s / 2)), k4 = f(add(s, k3, dt_s));
    s.p_L_m += dt_s / 6 * (k1.p_L_m + 2 * k2.p_L_m + 2 * k3.p_L_m + k4.p_L_m);
    s.v_L_mps += dt_s / 6 * (k1.v_L_mps + 2 * k2.v_L_mps + 2 * k3.v_L_mps + k4.v_L_mps);
  }
  return s;
}

TEST(Hcw, TheAccelerationFollowsTheClosedFormOverAnOrbit) {
  const double n = mean_motion(kEarthRadius_m + kAltitude_m);
  const RelativeState start{{2.0, -10.0, 1.5}, {0.05, -0.3, 0.02}};
  const double period_s = 2 * std::numbers::pi / n;
  const RelativeState numeric = integrate_hcw(start, n, period_s, period_s / 12000);
  const RelativeState exact = hcw_propagate(start, n, period_s);
  // Within 1 mm per metre of initial offset.
  EXPECT_LT((numeric.p_L_m - exact.p_L_m).norm(), 1e-3 * start.p_L_m.norm());
  // A 0.3 m/s along-track drift is not a straight line: the orbit bends it by kilometres.
  EXPECT_GT((exact.p_L_m - (start.p_L_m + period_s * start.v_L_mps)).norm(), 1000.0);
}

TEST(Hcw, TheTwoToOneEllipseClosesAfterOnePeriod) {
  const double n = mean_motion(kEarthRadius_m + kAltitude_m);
  const RelativeState start = closed_ellipse_start({5.0, 0.0, 0.0}, n);
  const double period_s = 2 * std::numbers::pi / n;
  EXPECT_LT((hcw_propagate(start, n, period_s).p_L_m - start.p_L_m).norm(), 1e-2);
  EXPECT_LT((integrate_hcw(start, n, period_s, period_s / 12000).p_L_m - start.p_L_m).norm(), 1e-2);
  // An ellipse twice as long along-track as radially: a quarter period on, 10 m along-track
  // on the radial axis; half a period on, on the far side at -5 m radial.
  const RelativeState quarter = hcw_propagate(start, n, period_s / 4);
  EXPECT_NEAR(quarter.p_L_m.x(), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(quarter.p_L_m.y()), 10.0, 1e-9);
  const RelativeState half = hcw_propagate(start, n, period_s / 2);
  EXPECT_NEAR(half.p_L_m.x(), -5.0, 1e-9);
  EXPECT_NEAR(half.p_L_m.y(), 0.0, 1e-9);
}

TEST(Hcw, AgreesWithTwoBodyForATenMetreSeparationOver100s) {
  const OrbitState reference = circular_orbit(kAltitude_m, 0.9, 0.4, 0.2);
  const double n = mean_motion(reference.r_E_m.norm());
  const RelativeState start{{3.0, 9.0, -2.0}, {0.02, -0.3, 0.01}};
  OrbitState ref = reference, body = absolute_state(reference, start);
  for (int i = 0; i < 1000; ++i) {
    ref = rk4_step(ref, 0.1, false);
    body = rk4_step(body, 0.1, false);
  }
  const RelativeState two_body = relative_state(ref, body);
  const RelativeState hcw = hcw_propagate(start, n, 100.0);
  EXPECT_LT((two_body.p_L_m - hcw.p_L_m).norm(), 1e-2);
  // The relative frame is right: LVLH round trip.
  const RelativeState back = relative_state(reference, absolute_state(reference, start));
  EXPECT_LT((back.p_L_m - start.p_L_m).norm(), 1e-6);
  EXPECT_LT((back.v_L_mps - start.v_L_mps).norm(), 1e-9);
}

}  // namespace
}  // namespace avt
