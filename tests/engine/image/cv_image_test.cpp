// The OpenCV bridge: views without copies, in both directions, and a clear refusal of a
// matrix of the wrong type.
#include "engine/image/cv_image.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

TEST(CvImage, AViewWritesTheImagesOwnPixels) {
  Image8u3 image(6, 4);
  cv::Mat view = cv_view(image);
  EXPECT_EQ(view.data, image.data());
  EXPECT_EQ(view.type(), CV_8UC3);
  EXPECT_EQ(view.size(), cv::Size(6, 4));
  view.setTo(cv::Scalar(1, 2, 3));
  EXPECT_EQ(image.at(3, 5, 2), 3);
  EXPECT_TRUE(cv_view(Image32f1()).empty());
}

TEST(CvImage, AnImageFromAMatrixSharesItAndOutlivesIt) {
  Image32f1 image;
  const float* pixels = nullptr;
  {
    cv::Mat depth(3, 5, CV_32FC1, cv::Scalar(4.5f));
    pixels = depth.ptr<float>();
    image = image_from_cv<Image32f1>(depth);
  }
  EXPECT_EQ(image.data(), pixels);  // no copy
  EXPECT_EQ(image.width_px(), 5);
  EXPECT_EQ(image.height_px(), 3);
  EXPECT_EQ(image.at(2, 4), 4.5f);  // still valid: the image holds the matrix's reference
}

TEST(CvImage, ARegionOfInterestKeepsItsStride) {
  cv::Mat big(10, 10, CV_8UC1, cv::Scalar(0));
  big(cv::Rect(2, 3, 4, 2)).setTo(9);
  const Image8u1 roi = image_from_cv<Image8u1>(big(cv::Rect(2, 3, 4, 2)));
  EXPECT_FALSE(roi.is_packed());
  EXPECT_EQ(roi.row_stride_bytes(), 10u);
  EXPECT_EQ(roi.at(1, 3), 9);
  EXPECT_EQ(cv::countNonZero(cv_view(roi)), 8);
}

TEST(CvImage, AMatrixOfAnotherTypeIsRefused) {
  EXPECT_THROW(image_from_cv<Image8u3>(cv::Mat(2, 2, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(image_from_cv<Image32f1>(cv::Mat(2, 2, CV_64FC1)), std::invalid_argument);
  EXPECT_TRUE(image_from_cv<Image8u3>(cv::Mat()).empty());
}

TEST(CvImage, RectsConvertBothWays) {
  const PixelRect r{1, 2, 3, 4};
  EXPECT_EQ(to_cv(r), cv::Rect(1, 2, 3, 4));
  EXPECT_EQ(from_cv(to_cv(r)), r);
}

}  // namespace
}  // namespace avt
