// The pointing law against geometry: the turn it commands carries the line of sight onto z_C.
#include "engine/env/pointing_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/Geometry>
#include <numbers>

namespace avt {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(PointingLaw, TurnCarriesTheOpticalAxisOntoTheLineOfSight) {
  for (const Eigen::Vector3d& p_C : {Eigen::Vector3d(1, 0.5, 5), Eigen::Vector3d(-3, 2, 1), Eigen::Vector3d(0, -0.2, 9)}) {
    const Eigen::Vector3d turn = turn_towards_C(p_C);
    const Eigen::Matrix3d R_C_Cnew = Eigen::AngleAxisd(turn.norm(), turn.normalized()).toRotationMatrix();
    // The new optical axis, in the old C, is the direction of the point.
    EXPECT_LT((R_C_Cnew * Eigen::Vector3d::UnitZ() - p_C.normalized()).norm(), 1e-12);
    // No roll: the turn's axis is perpendicular to both.
    EXPECT_NEAR(turn.z(), 0, 1e-15);
    EXPECT_NEAR(turn.norm(), pointing_error_deg(p_C) * kDeg, 1e-12);
  }
  EXPECT_EQ(turn_towards_C({0, 0, 4}), Eigen::Vector3d::Zero());
  EXPECT_EQ(turn_towards_C({1, 0, -4}), Eigen::Vector3d::Zero());  // behind the camera: no turn
}

TEST(PointingLaw, PixelRayAndPointingError) {
  CameraSpec camera;  // 256 px, 60 deg
  const Intrinsics K = Intrinsics::from_camera(camera);
  // The principal point needs no turn; the right edge's middle is half the field of view off.
  EXPECT_LT(turn_towards_pixel_C(K, K.cx, K.cy).norm(), 1e-15);
  const Eigen::Vector3d edge = turn_towards_pixel_C(K, K.width_px, K.cy);
  EXPECT_NEAR(edge.norm(), 30 * kDeg, 1e-12);
  EXPECT_GT(edge.y(), 0);  // +x of the image: a positive turn about y_C
  EXPECT_NEAR(pointing_error_deg({0, 3, 3}), 45, 1e-12);
  EXPECT_EQ(pointing_error_deg({0, 0, 7}), 0);
  EXPECT_EQ(pointing_error_deg({0, 0, 0}), 0);
}

}  // namespace
}  // namespace avt
