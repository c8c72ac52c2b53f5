#include "engine/io/video_writer.h"

#include <cstdlib>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "engine/io/atomic_file.h"

namespace avt {

VideoWriter::VideoWriter(const std::filesystem::path& path, cv::Size frame_size, double fps)
    : path_(path), writer_(std::make_unique<cv::VideoWriter>()) {
  // Fragmented MP4: every keyframe closes a fragment, so a killed run leaves a playable file.
  setenv("OPENCV_FFMPEG_WRITER_OPTIONS", "movflags;frag_keyframe+empty_moov+default_base_moof", 0);
  const std::filesystem::path temporary = partial_path(path_);
  const bool opened = writer_->open(temporary.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'),
                                    fps, frame_size, true);
  if (!opened) throw std::runtime_error("cannot open an H.264 writer for " + temporary.string());
}

VideoWriter::~VideoWriter() { close(); }

void VideoWriter::write(const cv::Mat& bgr_frame) {
  writer_->write(bgr_frame);
  ++frames_;
}

void VideoWriter::close() {
  if (!writer_->isOpened()) return;
  writer_->release();
  std::filesystem::rename(partial_path(path_), path_);
}

}  // namespace avt
