#pragma once
// The window as images: PNG screenshots and an MP4 of every frame (engine/io/video_writer.h),
// from the frame read back once per UI frame when either is wanted.
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

#include "engine/io/video_writer.h"

namespace avt {

// Writes a BGR image as PNG atomically (NAME.part.png, then renamed).
void write_screenshot(const cv::Mat& bgr, const std::filesystem::path& path);

class WindowRecorder {
 public:
  // fps: the UI's frame rate, so the video plays in the UI's time.
  void start(const std::filesystem::path& path, cv::Size frame_size, double fps);
  // Appends a frame (resized to the video's size if the window changed size).
  void write(const cv::Mat& bgr);
  // Closes the file; returns the number of frames it holds.
  int stop();
  bool recording() const { return writer_ != nullptr; }

 private:
  std::unique_ptr<VideoWriter> writer_;
  cv::Size size_;      // px of the video
  cv::Mat resized_;    // staging when the window size differs
};

}  // namespace avt
