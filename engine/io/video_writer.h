#pragma once
// H.264 MP4 through OpenCV's FFmpeg backend, written as fragmented MP4 so the file stays
// playable even if the process dies mid-run; renamed into place when closed.
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>

namespace cv {
class VideoWriter;
}

namespace avt {

class VideoWriter {
 public:
  // Throws std::runtime_error when no H.264 encoder is available.
  VideoWriter(const std::filesystem::path& path, cv::Size frame_size, double fps);
  ~VideoWriter();  // closes (finalises) the file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const cv::Mat& bgr_frame);
  void close();
  int frames_written() const { return frames_; }

 private:
  std::filesystem::path path_;
  std::unique_ptr<cv::VideoWriter> writer_;
  int frames_ = 0;
};

}  // namespace avt
