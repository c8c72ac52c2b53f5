#include "engine/render/intrinsics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace avt {
namespace {

TEST(Intrinsics, FollowPaperEquationFourInRadians) {
  const Intrinsics k = Intrinsics::from_camera(CameraSpec{});
  const double f = 256.0 / (2.0 * std::tan(30.0 * std::numbers::pi / 180.0));
  EXPECT_NEAR(k.fx, f, 1e-9);
  EXPECT_NEAR(k.fy, f, 1e-9);
  EXPECT_NEAR(k.fx, 221.7025, 1e-3);
  Eigen::Matrix3d expected;
  expected << f, 0, 128, 0, f, 128, 0, 0, 1;
  EXPECT_TRUE(k.matrix().isApprox(expected));
}

TEST(Intrinsics, ProjectAndBackProjectAreInverse) {
  const Intrinsics k = Intrinsics::from_camera(CameraSpec{});
  const Eigen::Vector3d p(0.7, -0.4, 6.0);
  const Eigen::Vector2d uv = k.project(p);
  EXPECT_TRUE(k.back_project(uv.x(), uv.y(), p.z()).isApprox(p));
}

TEST(Intrinsics, InViewIsThePyramidBetweenTheClips) {
  const Intrinsics k = Intrinsics::from_camera(CameraSpec{});
  const double edge = std::tan(30.0 * std::numbers::pi / 180.0);
  EXPECT_TRUE(k.in_view({0, 0, 5}));
  EXPECT_TRUE(k.in_view({0.99 * edge * 5, 0, 5}));
  EXPECT_FALSE(k.in_view({1.01 * edge * 5, 0, 5}));
  EXPECT_FALSE(k.in_view({0, -1.01 * edge * 5, 5}));
  EXPECT_FALSE(k.in_view({0, 0, 0.05}));   // inside the near clip
  EXPECT_FALSE(k.in_view({0, 0, 20.5}));   // beyond the far clip
  EXPECT_FALSE(k.in_view({0, 0, -5}));     // behind the camera
}

}  // namespace
}  // namespace avt
