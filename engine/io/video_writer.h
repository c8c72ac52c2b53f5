#pragma once
// H.264 MP4 written by an ffmpeg child process (Debian's ffmpeg) fed raw BGR frames through
// a pipe. The MP4 is fragmented with a keyframe every second, so what is on disk always
// plays; if this process dies, ffmpeg sees the pipe close and finishes the file itself.
// Written under NAME.part.mp4 and renamed into place when closed; a video whose frames were
// refused (a full disk) or whose writer is destroyed by an exception keeps the .part name.
//
// Failure policy: a missing ffmpeg, or one that exits with an error, is a std::runtime_error.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <sys/types.h>

#include "engine/image/image.h"

namespace avt {

class VideoWriter {
 public:
  VideoWriter(const std::filesystem::path& path, int width_px, int height_px, double fps);
  ~VideoWriter();  // closes (finalises) the file
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  void write(const Image8u3& bgr_frame);  // BGR order, of the constructor's size
  void close();
  int frames_written() const { return frames_; }

 private:
  std::string failure(const std::string& what) const;  // "cannot write X.part.mp4: what (disk state)"

  std::filesystem::path path_;
  int width_px_;
  int height_px_;
  FILE* pipe_ = nullptr;  // ffmpeg's stdin
  FILE* ffmpeg_log_ = nullptr;  // ffmpeg's stderr: an unlinked scratch file
  pid_t ffmpeg_ = -1;
  int frames_ = 0;
  bool keep_partial_ = false;  // a failed write or an unwinding destructor: no rename
  int uncaught_at_start_ = std::uncaught_exceptions();
};

}  // namespace avt
