#include "app/studio/recording/window_recorder.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "engine/image/cv_image.h"
#include "engine/io/image_file.h"

namespace avt {

// The window's frames are BGR, as the video writer takes them; image files are RGB.
void write_screenshot(const cv::Mat& bgr, const std::filesystem::path& path) {
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  write_image_rgb(image_from_cv<Image8u3>(rgb), path);
}

void WindowRecorder::start(const std::filesystem::path& path, cv::Size frame_size, double fps) {
  // H.264 wants even sizes: drop an odd last row or column.
  size_ = cv::Size(frame_size.width & ~1, frame_size.height & ~1);
  writer_ = std::make_unique<VideoWriter>(path, size_.width, size_.height, fps);
}

void WindowRecorder::write(const cv::Mat& bgr) {
  if (!writer_) return;
  if (bgr.size() == size_) {
    writer_->write(image_from_cv<Image8u3>(bgr));
    return;
  }
  cv::resize(bgr, resized_, size_);
  writer_->write(image_from_cv<Image8u3>(resized_));
}

int WindowRecorder::stop() {
  if (!writer_) return 0;
  const int frames = writer_->frames_written();
  writer_->close();
  writer_.reset();
  return frames;
}

}  // namespace avt
