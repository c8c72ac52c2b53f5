// The sun gizmo's drag: pixels to degrees at kSunDegPerPx, wrapped and clamped, and a sun given
// as a direction in I stays a direction, turned by the same angles.
#include "app/studio/panels/sun_drag.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

SkyView sky_at_reset() {
  SkyView sky;
  sky.T_I_C0 = Eigen::Translation3d(0, 0, 0.25) * Eigen::Isometry3d::Identity();
  sky.p_I_target0_m = {0.4, -0.2, 6};
  return sky;
}

TEST(SunDrag, PixelsRightTurnTheAzimuthAndPixelsUpRaiseTheSun) {
  const SunAngles start{-24, 17};
  const SunAngles a = dragged_sun_angles(start, 40, 0);
  EXPECT_DOUBLE_EQ(a.azimuth_deg, -24 + 40 * kSunDegPerPx);
  EXPECT_DOUBLE_EQ(a.elevation_deg, 17);
  EXPECT_DOUBLE_EQ(dragged_sun_angles(start, 0, -30).elevation_deg, 17 + 30 * kSunDegPerPx);
  // Azimuth wraps into (-180, 180]; elevation stops at the poles.
  EXPECT_DOUBLE_EQ(dragged_sun_angles({170, 0}, 40, 0).azimuth_deg, -170);
  EXPECT_DOUBLE_EQ(dragged_sun_angles({-170, 0}, -20, 0).azimuth_deg, 180);
  EXPECT_DOUBLE_EQ(dragged_sun_angles({0, 80}, 0, -100).elevation_deg, 90);
  EXPECT_DOUBLE_EQ(dragged_sun_angles({0, -80}, 0, 100).elevation_deg, -90);
}

TEST(SunDrag, ADirectionInIStaysADirectionTurnedByTheSameAngles) {
  const SkyView sky = sky_at_reset();
  LightingSpec by_angles;
  by_angles.sun_azimuth_deg = 30;
  by_angles.sun_elevation_deg = -10;
  LightingSpec by_direction;
  by_direction.sun_direction_I = sun_direction_of(by_angles, sky);
  const SunAngles start = sun_angles_of(by_direction, sky);
  EXPECT_NEAR(start.azimuth_deg, 30, 1e-9);
  EXPECT_NEAR(start.elevation_deg, -10, 1e-9);
  const SunAngles turned = dragged_sun_angles(start, 60, 20);
  set_sun_angles(by_angles, turned, sky);
  set_sun_angles(by_direction, turned, sky);
  EXPECT_DOUBLE_EQ(by_angles.sun_azimuth_deg, 60);
  EXPECT_NEAR(by_angles.sun_elevation_deg, -20, 1e-12);
  EXPECT_EQ(by_direction.sun_azimuth_deg, LightingSpec{}.sun_azimuth_deg) << "the angles stay unused";
  EXPECT_NEAR(by_direction.sun_direction_I.norm(), 1, 1e-12);
  EXPECT_TRUE(by_direction.sun_direction_I.isApprox(sun_direction_of(by_angles, sky), 1e-12));
}

}  // namespace
}  // namespace avt
