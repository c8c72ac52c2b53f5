#include "engine/io/video_writer.h"
#include "engine/image/cv_image.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <thread>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

namespace avt {
namespace {

// Frame i: black with a white square that moves right by 2 px per frame.
Image8u3 frame(int i) {
  Image8u3 f(128, 96);
  cv::Mat view = cv_view(f);
  cv::rectangle(view, cv::Rect(10 + 2 * i, 30, 24, 24), cv::Scalar(255, 255, 255), cv::FILLED);
  return f;
}

int count_frames(const std::filesystem::path& path, cv::Mat* last = nullptr) {
  cv::VideoCapture in(path.string(), cv::CAP_FFMPEG);
  if (!in.isOpened()) return -1;
  int n = 0;
  for (cv::Mat f; in.read(f); ++n)
    if (last) f.copyTo(*last);
  return n;
}

TEST(VideoWriter, WritesAnMp4ThatDecodesFrameForFrame) {
  const auto path = std::filesystem::temp_directory_path() / ("avt_video_" + std::to_string(::getpid()) + ".mp4");
  {
    VideoWriter video(path, 128, 96, 10);
    for (int i = 0; i < 30; ++i) video.write(frame(i));
    EXPECT_EQ(video.frames_written(), 30);
  }  // the destructor finalises and renames
  cv::Mat last;
  ASSERT_EQ(count_frames(path, &last), 30);
  ASSERT_EQ(last.size(), cv::Size(128, 96));
  // Lossy, but the square is where frame 29 put it.
  cv::Mat gray;
  cv::cvtColor(last, gray, cv::COLOR_BGR2GRAY);
  const cv::Moments m = cv::moments(gray > 128, true);
  ASSERT_GT(m.m00, 300);
  EXPECT_NEAR(m.m10 / m.m00, 10 + 2 * 29 + 11.5, 2.0);
  std::filesystem::remove(path);
}

// A run killed mid-video (SIGKILL: no destructor, no close) still leaves a playable file:
// ffmpeg sees its input end and finishes the fragments it has.
TEST(VideoWriter, AKilledRunLeavesAPlayableFile) {
  const auto path = std::filesystem::temp_directory_path() / ("avt_video_killed_" + std::to_string(::getpid()) + ".mp4");
  const auto partial = path.parent_path() / (path.stem().string() + ".part.mp4");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    VideoWriter video(path, 128, 96, 10);
    for (int i = 0; i < 60; ++i) video.write(frame(i));
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  // ffmpeg finishes on its own after the pipe closes: wait for it (a timeout, not a rate).
  int frames = -1;
  for (int tries = 0; tries < 600 && frames != 60; ++tries) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    frames = count_frames(partial);
  }
  EXPECT_EQ(frames, 60);
  EXPECT_FALSE(std::filesystem::exists(path));  // never renamed: it did not finish
  std::filesystem::remove(partial);
}

TEST(VideoWriter, AFrameOfTheWrongSizeIsRefused) {
  const auto path = std::filesystem::temp_directory_path() / ("avt_video_size_" + std::to_string(::getpid()) + ".mp4");
  VideoWriter video(path, 128, 96, 10);
  EXPECT_THROW(video.write(Image8u3(10, 10)), std::invalid_argument);
  video.write(frame(0));
  video.close();
  EXPECT_EQ(count_frames(path), 1);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace avt
