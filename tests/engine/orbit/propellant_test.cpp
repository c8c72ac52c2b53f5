#include "engine/orbit/propellant.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/orbit/earth.h"

namespace avt {
namespace {

TEST(Propellant, FollowsTheRocketEquation) {
  // 10 m/s on the paper's 113.9 kg chaser with a 220 s hydrazine thruster.
  const double m0 = 113.9, dv = 10.0, isp = 220.0;
  const double burnt = propellant_kg(m0, dv, isp);
  // Back through the equation: dv = Isp g0 ln(m0 / m1).
  EXPECT_NEAR(isp * kStandardGravity_mps2 * std::log(m0 / (m0 - burnt)), dv, 1e-6 * dv);
  EXPECT_NEAR(burnt, 0.5267, 1e-4);  // about half a kilogram
  EXPECT_EQ(propellant_kg(m0, 0.0, isp), 0.0);
  // Small burns: nearly linear, m0 dv / (Isp g0).
  const double linear_kg = m0 * 1e-3 / (isp * kStandardGravity_mps2);
  EXPECT_NEAR(propellant_kg(m0, 1e-3, isp) / linear_kg, 1.0, 1e-6);
}

}  // namespace
}  // namespace avt
