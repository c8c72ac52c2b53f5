// Frames as the networks take them: resized, planar, depth over the far clip; the history
// repeats the first frame at an episode's start.
#include "agents/dqn/frame_encoder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "agents/dqn/frame_history.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

TEST(FrameEncoder, ResizesToPlanarBytesWithDepthOverTheFarClip) {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.depth_far_m = 20;
  Observation observation;
  observation.rgb = image_from_cv<Image8u3>(cv::Mat(128, 128, CV_8UC3, cv::Scalar(10, 20, 30)));
  observation.depth_m = image_from_cv<Image32f1>(cv::Mat(128, 128, CV_32FC1, cv::Scalar(5.0f)));
  // The left half is farther than the far clip would allow: it saturates at 255.
  cv_view(observation.depth_m)(cv::Rect(0, 0, 64, 128)).setTo(30.0f);
  Frame frame;
  FrameEncoder(spec).encode(observation, frame);
  ASSERT_EQ(frame.size(), static_cast<std::size_t>(4 * 32 * 32));
  const int plane = 32 * 32;
  EXPECT_EQ(frame[0], 10);
  EXPECT_EQ(frame[plane], 20);
  EXPECT_EQ(frame[2 * plane], 30);
  EXPECT_EQ(frame[3 * plane + 31], 64);  // 5 m / 20 m * 255 = 63.75 -> 64 (right half)
  EXPECT_EQ(frame[3 * plane + 0], 255);  // beyond the clip (left half)
  // Colour input keeps only the three colour planes.
  spec.input = QInput::Color;
  FrameEncoder(spec).encode(observation, frame);
  EXPECT_EQ(frame.size(), static_cast<std::size_t>(3 * plane));
}

// A camera that already has the network's size (camera.supersample) is read as it is: every
// pixel lands in its plane unchanged.
TEST(FrameEncoder, ANativeSizeFrameIsReadWithoutResizing) {
  NetworkSpec spec;
  spec.resolution_px = 8;
  spec.depth_far_m = 10;
  Observation observation;
  observation.rgb.create(8, 8);
  observation.depth_m.create(8, 8);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      for (int c = 0; c < 3; ++c) observation.rgb.at(y, x, c) = static_cast<std::uint8_t>(16 * x + 2 * y + c);
      observation.depth_m.at(y, x) = 0.4f * static_cast<float>(x);  // x / 25 of the far clip
    }
  Frame frame;
  FrameEncoder(spec).encode(observation, frame);
  const int plane = 64;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      for (int c = 0; c < 3; ++c) ASSERT_EQ(frame[c * plane + 8 * y + x], 16 * x + 2 * y + c);
      ASSERT_EQ(frame[3 * plane + 8 * y + x], static_cast<int>(std::lround(0.4 * x / 10 * 255)));
    }
}

TEST(FrameHistory, StartsFullOfTheFirstFrameThenShiftsOldestFirst) {
  NetworkSpec spec;
  spec.resolution_px = 32;
  spec.history = 3;
  FrameHistory history(spec);
  const auto frame = [&](int tag) { return Frame(spec.frame_bytes(), static_cast<std::uint8_t>(tag)); };
  const auto tags = [&] {
    std::vector<int> t;
    for (int f = 0; f < spec.history; ++f) t.push_back(history.state()[f * spec.frame_bytes()]);
    return t;
  };
  history.reset(frame(7));
  EXPECT_EQ(tags(), (std::vector<int>{7, 7, 7}));
  history.push(frame(8));
  history.push(frame(9));
  history.push(frame(10));
  EXPECT_EQ(tags(), (std::vector<int>{8, 9, 10}));
  EXPECT_EQ(history.state().size(), static_cast<std::size_t>(spec.state_bytes()));
}

}  // namespace
}  // namespace avt
