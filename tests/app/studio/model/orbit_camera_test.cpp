// The observer's orbit camera: it looks at its focus from its distance, keeps I's down as its
// down, pans in the image plane and zooms within bounds.
#include "app/studio/model/orbit_camera.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

TEST(OrbitCamera, LooksAtTheFocusFromItsDistance) {
  OrbitCamera orbit;
  const Eigen::Vector3d follow(1, 2, 5);
  const Eigen::Isometry3d T_I_O = orbit.pose(follow);
  const Eigen::Vector3d focus_O = T_I_O.inverse() * follow;
  EXPECT_NEAR(focus_O.x(), 0, 1e-9);
  EXPECT_NEAR(focus_O.y(), 0, 1e-9);
  EXPECT_NEAR(focus_O.z(), orbit.distance_m, 1e-9);
  EXPECT_NEAR(T_I_O.linear().determinant(), 1, 1e-9);
}

TEST(OrbitCamera, ZeroAnglesLookAlongTheChaserAxis) {
  OrbitCamera orbit;
  orbit.yaw_deg = 0;
  orbit.pitch_deg = 0;
  const Eigen::Matrix3d R_I_O = orbit.pose(Eigen::Vector3d::Zero()).linear();
  EXPECT_TRUE(R_I_O.isApprox(Eigen::Matrix3d::Identity(), 1e-12));
}

TEST(OrbitCamera, PositivePitchLooksFromAbove) {
  OrbitCamera orbit;
  orbit.pitch_deg = 30;
  // I's up is -y: an eye above the focus has a smaller y.
  EXPECT_LT(orbit.pose(Eigen::Vector3d::Zero()).translation().y(), 0);
}

TEST(OrbitCamera, PanningRightMovesTheFocusLeftInTheImage) {
  OrbitCamera orbit;
  orbit.follow = false;
  const Eigen::Isometry3d before = orbit.pose(Eigen::Vector3d::Zero());
  orbit.pan(100, 0, 0.01);
  const Eigen::Vector3d pan_O = before.linear().transpose() * orbit.pan_I_m;
  EXPECT_NEAR(pan_O.x(), -1.0, 1e-9);
  EXPECT_NEAR(pan_O.y(), 0.0, 1e-9);
}

TEST(OrbitCamera, ZoomAndPitchStayInBounds) {
  OrbitCamera orbit;
  orbit.zoom(1000);
  EXPECT_GE(orbit.distance_m, 0.5);
  orbit.zoom(-1000);
  EXPECT_LE(orbit.distance_m, 500);
  orbit.orbit(0, 10000);
  EXPECT_LE(orbit.pitch_deg, 89);
}

}  // namespace
}  // namespace avt
