#include "engine/sensors/depth_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "engine/image/cv_image.h"

namespace avt {
namespace {

const Intrinsics kCamera = Intrinsics::from_camera(CameraSpec{});  // 256 x 256 px, 60 deg

Image8u3 grey(int level) {
  Image8u3 image(kCamera.width_px, kCamera.height_px);
  cv_view(image).setTo(cv::Scalar::all(level));
  return image;
}

// The depth (along the optical axis) of a plane through (0, 0, z0) whose normal leans `tilt_deg`
// from -z towards +x, at each pixel centre: z = n.p0 / n.ray with ray = (x', y', 1).
Image32f1 tilted_plate(double z0_m, double tilt_deg) {
  const double a = tilt_deg * M_PI / 180;
  const Eigen::Vector3d n(std::sin(a), 0, -std::cos(a));
  Image32f1 depth(kCamera.width_px, kCamera.height_px);
  for (int y = 0; y < depth.height_px(); ++y)
    for (int x = 0; x < depth.width_px(); ++x) {
      const Eigen::Vector3d ray = kCamera.back_project(x + 0.5, y + 0.5, 1.0);
      const double z = n.dot(Eigen::Vector3d(0, 0, z0_m)) / n.dot(ray);
      depth.at(y, x) = z > 0 ? static_cast<float>(z) : 0.0f;
    }
  return depth;
}

// The analytic incidence angle at a pixel of that plane.
double plate_incidence_rad(double tilt_deg, int x, int y) {
  const double a = tilt_deg * M_PI / 180;
  const Eigen::Vector3d n(std::sin(a), 0, -std::cos(a));
  const Eigen::Vector3d ray = kCamera.back_project(x + 0.5, y + 0.5, 1.0).normalized();
  return std::acos(std::abs(n.dot(ray)));
}

DepthSensorSpec depth_spec() {
  DepthSensorSpec spec;
  spec.enabled = true;
  spec.noise_floor_m = 0.001;
  spec.noise_k_per_m = 0.0015;
  return spec;
}

Image32f1 sense(const DepthSensorSpec& spec, const Image8u3& rgb, const Image32f1& depth, std::uint64_t seed = 3) {
  SensorsSpec sensors;
  sensors.depth = spec;
  SensorState state;
  reset_sensor_state(sensors, seed, state);
  DepthModelScratch scratch;
  Image32f1 out;
  apply_depth_model(spec, state, kCamera, rgb, depth, out, scratch);
  return out;
}

int returns(const Image32f1& depth) { return cv::countNonZero(cv_view(depth)); }

TEST(DepthModel, NoiseSigmaOverAFlatPlateAt5And10MetresMatchesSigma0PlusKZSquared) {
  const DepthSensorSpec spec = depth_spec();
  for (const double z : {5.0, 10.0}) {
    const Image32f1 truth = tilted_plate(z, 0);
    const Image32f1 sensed = sense(spec, grey(128), truth);
    cv::Mat error;
    cv::subtract(cv_view(sensed), cv_view(truth), error, cv::noArray(), CV_64F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(error, mean, stddev);
    const double model = spec.noise_floor_m + spec.noise_k_per_m * z * z;
    EXPECT_NEAR(stddev[0], model, 0.1 * model) << z << " m";
    EXPECT_NEAR(mean[0], 0, 0.02 * model) << z << " m";
  }
}

TEST(DepthModel, APlateFacingTheCameraAt5MetresKeepsEveryPixel) {
  const Image32f1 sensed = sense(depth_spec(), grey(128), tilted_plate(5, 0));
  EXPECT_EQ(returns(sensed), kCamera.width_px * kCamera.height_px);
}

TEST(DepthModel, PixelsDarkerThanTheThresholdReadZero) {
  DepthSensorSpec spec = depth_spec();
  spec.min_brightness = 10;
  Image8u3 rgb = grey(128);
  cv_view(rgb)(cv::Rect(0, 0, 128, 256)).setTo(cv::Scalar(9, 10, 10));      // mean 9.67: dark
  cv_view(rgb)(cv::Rect(128, 0, 64, 256)).setTo(cv::Scalar(10, 10, 10));    // mean 10: kept
  const Image32f1 sensed = sense(spec, rgb, tilted_plate(5, 0));
  EXPECT_EQ(cv::countNonZero(cv_view(sensed)(cv::Rect(0, 0, 128, 256))), 0);
  EXPECT_EQ(cv::countNonZero(cv_view(sensed)(cv::Rect(128, 0, 128, 256))), 128 * 256);
}

TEST(DepthModel, PixelsBeyondTheMaximumRangeReadZero) {
  DepthSensorSpec spec = depth_spec();
  spec.max_range_m = 8;
  EXPECT_EQ(returns(sense(spec, grey(128), tilted_plate(8.5, 0))), 0);
  EXPECT_EQ(returns(sense(spec, grey(128), tilted_plate(7.5, 0))), kCamera.width_px * kCamera.height_px);
}

TEST(DepthModel, TheIncidenceFromTheDepthImageIsTheAnalyticOne) {
  const Image32f1 plate = tilted_plate(5, 50);
  for (const auto& [x, y] : std::vector<std::pair<int, int>>{{128, 128}, {20, 40}, {230, 200}, {0, 0}, {255, 255}})
    EXPECT_NEAR(incidence_rad(kCamera, plate, x, y), plate_incidence_rad(50, x, y), 1e-3) << x << ", " << y;
}

// Rays across the 60 deg view meet a plate tilted by 70 deg at 40..90 deg from its normal:
// those beyond the limit read 0, the others return.
TEST(DepthModel, PixelsSeenAtGrazingIncidenceReadZero) {
  DepthSensorSpec spec = depth_spec();
  spec.max_incidence_deg = 75;
  spec.max_range_m = 1000;  // the plate's far side would otherwise end at the range
  const double tilt_deg = 70;
  const Image32f1 plate = tilted_plate(5, tilt_deg);
  const Image32f1 sensed = sense(spec, grey(128), plate);
  const double limit = spec.max_incidence_deg * M_PI / 180;
  int dropped = 0, kept = 0;
  for (int y = 0; y < plate.height_px(); ++y)
    for (int x = 0; x < plate.width_px(); ++x) {
      if (!(plate.at(y, x) > 0)) continue;
      const double incidence = plate_incidence_rad(tilt_deg, x, y);
      if (std::abs(incidence - limit) < 0.2 * M_PI / 180) continue;  // the boundary itself
      if (incidence > limit) {
        EXPECT_EQ(sensed.at(y, x), 0.0f) << x << ", " << y;
        ++dropped;
      } else {
        EXPECT_GT(sensed.at(y, x), 0.0f) << x << ", " << y;
        ++kept;
      }
    }
  EXPECT_GT(dropped, 1000);
  EXPECT_GT(kept, 1000);
}

TEST(DepthModel, NoReturnStaysZeroAndNoNoiseMakesOne) {
  Image32f1 empty(kCamera.width_px, kCamera.height_px);  // the render's "nothing in range"
  EXPECT_EQ(returns(sense(depth_spec(), grey(128), empty)), 0);
}

}  // namespace
}  // namespace avt
