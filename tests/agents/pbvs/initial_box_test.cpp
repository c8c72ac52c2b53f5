#include "agents/pbvs/initial_box.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace avt {
namespace {

constexpr double kFar_m = 20;

cv::Mat empty_depth() { return cv::Mat(256, 256, CV_32FC1, cv::Scalar(0)); }

TEST(InitialBox, MatchesTheDrawnBlob) {
  // A filled ellipse (the target) and a smaller square (debris): the box is the ellipse's.
  cv::Mat depth_m = empty_depth();
  cv::ellipse(depth_m, cv::Point(120, 90), cv::Size(40, 25), 0, 0, 360, cv::Scalar(7.0), cv::FILLED);
  cv::rectangle(depth_m, cv::Rect(200, 200, 12, 12), cv::Scalar(3.0), cv::FILLED);
  const cv::Mat drawn = depth_m > 6;
  const auto box = initial_box(depth_m, kFar_m);
  ASSERT_TRUE(box);
  EXPECT_EQ(*box, cv::boundingRect(drawn));
  EXPECT_EQ(*box, cv::Rect(80, 65, 81, 51));
}

TEST(InitialBox, IgnoresDepthAtOrBeyondTheFarClip) {
  cv::Mat depth_m = empty_depth();
  depth_m(cv::Rect(0, 0, 200, 200)).setTo(kFar_m);
  depth_m(cv::Rect(210, 30, 20, 40)).setTo(9.0);
  const auto box = initial_box(depth_m, kFar_m);
  ASSERT_TRUE(box);
  EXPECT_EQ(*box, cv::Rect(210, 30, 20, 40));
}

TEST(InitialBox, NothingOrTooSmallGivesNoBox) {
  cv::Mat depth_m = empty_depth();
  EXPECT_FALSE(initial_box(depth_m, kFar_m));
  depth_m(cv::Rect(50, 50, kMinInitialBoxSide_px - 1, 30)).setTo(5.0);
  EXPECT_FALSE(initial_box(depth_m, kFar_m));
}

}  // namespace
}  // namespace avt
