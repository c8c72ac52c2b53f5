#include "agents/pbvs/frustum_average.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

Intrinsics default_camera() { return Intrinsics::from_camera(CameraSpec{}); }

TEST(FrustumAverage, FrontoParallelPlaneGivesBackProjectedBoxCentre) {
  // A plane at z = 5 m filling the box: the mean point is the box centre seen at 5 m.
  const Intrinsics k = default_camera();
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  const cv::Rect box(60, 80, 41, 30);
  depth_m(box).setTo(5.0);
  const auto p_C_T = frustum_average(depth_m, box, k);
  ASSERT_TRUE(p_C_T);
  const Eigen::Vector3d expected = k.back_project(box.x + box.width / 2.0, box.y + box.height / 2.0, 5.0);
  EXPECT_NEAR((*p_C_T - expected).norm(), 0, 1e-6) << p_C_T->transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(p_C_T->z(), 5.0, 1e-6);
}

TEST(FrustumAverage, IgnoresEmptyAndOutOfRangePixels) {
  // Only depths in (0, far) count: zeros, the far clip and beyond are left out.
  const Intrinsics k = default_camera();
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  const cv::Rect box(100, 100, 40, 40);
  const cv::Rect plane(110, 120, 10, 10);
  depth_m(box).setTo(k.far_m);
  depth_m(cv::Rect(100, 100, 40, 5)).setTo(0);
  depth_m(plane).setTo(3.0);
  const auto p_C_T = frustum_average(depth_m, box, k);
  ASSERT_TRUE(p_C_T);
  EXPECT_NEAR((*p_C_T - k.back_project(115, 125, 3.0)).norm(), 0, 1e-6);
}

TEST(FrustumAverage, BoxPartlyOutsideTheImageIsClipped) {
  const Intrinsics k = default_camera();
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(2.0));
  const auto p_C_T = frustum_average(depth_m, cv::Rect(-20, -20, 60, 60), k);
  ASSERT_TRUE(p_C_T);
  EXPECT_NEAR((*p_C_T - k.back_project(20, 20, 2.0)).norm(), 0, 1e-6);
}

TEST(FrustumAverage, NoValidPixelGivesNothing) {
  const Intrinsics k = default_camera();
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  depth_m(cv::Rect(0, 0, 10, 10)).setTo(4.0);
  EXPECT_FALSE(frustum_average(depth_m, cv::Rect(50, 50, 20, 20), k));
  EXPECT_FALSE(frustum_average(depth_m, cv::Rect(300, 300, 20, 20), k));  // entirely outside
}

}  // namespace
}  // namespace avt
