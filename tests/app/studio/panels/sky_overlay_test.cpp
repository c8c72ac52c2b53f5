// The observer's sky overlay against the frames' definitions (scene_spec.h, Boresight): under
// V-bar the direction of flight is the camera's +z, the nadir +y; under R-bar flight is -y and
// the Earth -z; the sun line points against the sunlight. On screen, the along-track arrow runs
// where the view projector puts +y_L.
#include "app/studio/panels/sky_overlay.h"

#include <gtest/gtest.h>

#include <cmath>

#include "engine/orbit/relative_dynamics.h"

namespace avt {
namespace {

SkyView sky_for(Boresight boresight) {
  SkyView sky;
  sky.R_L_I = R_L_I(boresight);
  return sky;
}

Eigen::Vector3d direction(const OverlayLine& line) { return (line.to_I_m - line.from_I_m).normalized(); }

TEST(SkyOverlay, VBarFliesAlongTheBoresightWithTheEarthBelowTheImage) {
  const Eigen::Vector3d target(0.5, 0, 5), chaser(0, 0, 0.2);
  const SkyOverlay o = sky_overlay(sky_for(Boresight::VBar), target, chaser, {0, 0, 1});
  ASSERT_EQ(o.orbit.size(), 5u);
  // x_L (radial, away from the Earth) = -y_I; y_L (flight) = +z_I; z_L = -x_I.
  EXPECT_TRUE(direction(o.orbit[0]).isApprox(Eigen::Vector3d(0, -1, 0)));
  EXPECT_TRUE(direction(o.orbit[1]).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(direction(o.orbit[2]).isApprox(Eigen::Vector3d(-1, 0, 0)));
  EXPECT_EQ(o.orbit[0].from_I_m, target);
  EXPECT_NEAR((o.orbit[0].to_I_m - target).norm(), kLvlhAxisLengthM, 1e-12);
  // The flight arrow from the reference point, the nadir from the chaser.
  EXPECT_EQ(o.orbit[3].from_I_m, Eigen::Vector3d::Zero());
  EXPECT_TRUE(direction(o.orbit[3]).isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_EQ(o.orbit[4].from_I_m, chaser);
  EXPECT_TRUE(direction(o.orbit[4]).isApprox(Eigen::Vector3d(0, 1, 0)));
  // Front-lit: the light travels along +z, so the sun is towards -z from the target.
  EXPECT_TRUE(direction(o.sun).isApprox(Eigen::Vector3d(0, 0, -1)));
  EXPECT_NEAR((o.sun.to_I_m - target).norm(), kSkyLineLengthM, 1e-12);
}

TEST(SkyOverlay, RBarLooksUpWithTheEarthBehindTheChaser) {
  const SkyOverlay o = sky_overlay(sky_for(Boresight::RBar), {0, 0, 5}, {0, 0, 0}, {1, 0, 0});
  EXPECT_TRUE(direction(o.orbit[0]).isApprox(Eigen::Vector3d(0, 0, 1)));   // x_L = z_I
  EXPECT_TRUE(direction(o.orbit[3]).isApprox(Eigen::Vector3d(0, -1, 0)));  // flight: y_L = -y_I
  EXPECT_TRUE(direction(o.orbit[4]).isApprox(Eigen::Vector3d(0, 0, -1)));  // nadir: -x_L = -z_I
  // A right-handed frame.
  const Eigen::Matrix3d axes = lvlh_axes_I(R_L_I(Boresight::RBar));
  EXPECT_TRUE(axes.col(0).cross(axes.col(1)).isApprox(axes.col(2)));
}

TEST(SkyOverlay, TheLightingsEarthIsDrawnWhenItIsNotAtTheOrbitsNadir) {
  SkyView sky = sky_for(Boresight::VBar);
  sky.earth_visible = true;
  sky.earth_nadir_I = Eigen::Vector3d(0, 1, 0);  // the orbit's nadir under V-bar: one line
  EXPECT_EQ(sky_overlay(sky, {0, 0, 5}, {0, 0, 0}, {0, 0, 1}).orbit.size(), 5u);
  sky.earth_nadir_I = Eigen::Vector3d(0, 0.8, 0.6);
  const SkyOverlay o = sky_overlay(sky, {0, 0, 5}, {0, 0, 0}, {0, 0, 1});
  ASSERT_EQ(o.orbit.size(), 6u);
  EXPECT_TRUE(direction(o.orbit[5]).isApprox(sky.earth_nadir_I));
}

TEST(SkyOverlay, TheAlongTrackArrowRunsOnScreenWhereTheProjectorPutsPlusYL) {
  // An observer above and behind the chaser, looking at the target at an angle.
  const Eigen::Vector3d eye(3, -4, -2), target(0.5, 0.2, 5);
  const Eigen::Vector3d z = (target - eye).normalized(), x = Eigen::Vector3d::UnitY().cross(z).normalized();
  Eigen::Isometry3d T_I_O = Eigen::Isometry3d::Identity();
  T_I_O.linear() << x, z.cross(x), z;
  T_I_O.translation() = eye;
  CameraSpec c;
  c.width_px = c.height_px = 384;
  c.fov_x_deg = c.fov_y_deg = 55;
  const ViewProjector view(T_I_O, Intrinsics::from_camera(c), ImVec2(100, 50), 1.5f);
  const SkyView sky = sky_for(Boresight::VBar);
  const SkyOverlay o = sky_overlay(sky, target, Eigen::Vector3d::Zero(), {0, 0, 1});
  const OverlayLine& along = o.orbit[1];
  const ImVec2 a = *view.point(along.from_I_m), b = *view.point(along.to_I_m);
  // +y_L of R_L_I, projected from the target by the projector itself.
  const Eigen::Vector3d y_L_I = R_L_I(Boresight::VBar).transpose() * Eigen::Vector3d::UnitY();
  const ImVec2 tip = *view.point(target + 0.01 * y_L_I);
  const double arrow = std::atan2(b.y - a.y, b.x - a.x), expected = std::atan2(tip.y - a.y, tip.x - a.x);
  EXPECT_NEAR(arrow, expected, 0.02) << "rad on screen";
  EXPECT_GT(std::hypot(b.x - a.x, b.y - a.y), 20) << "px: long enough to see";
}

}  // namespace
}  // namespace avt
