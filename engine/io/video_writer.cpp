#include "engine/io/video_writer.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/io/atomic_file.h"

extern char** environ;

namespace avt {

namespace {

// ffmpeg reading raw BGR frames on stdin: x264, a keyframe every second and one fragment per
// keyframe, each flushed to disk as it closes.
std::vector<std::string> ffmpeg_arguments(const std::filesystem::path& out, int width_px, int height_px, double fps) {
  const std::string rate = std::to_string(fps);
  const std::string gop = std::to_string(std::max(1, static_cast<int>(fps + 0.5)));
  return {"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "bgr24", "-s",
          std::to_string(width_px) + "x" + std::to_string(height_px), "-r", rate, "-i", "pipe:0",
          "-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", "-g", gop,
          "-movflags", "frag_keyframe+empty_moov+default_base_moof", "-flush_packets", "1", "-f", "mp4",
          out.string()};
}

}  // namespace

VideoWriter::VideoWriter(const std::filesystem::path& path, int width_px, int height_px, double fps)
    : path_(path), width_px_(width_px), height_px_(height_px) {
  // A dead ffmpeg must surface as a write error here, not kill us with SIGPIPE.
  std::signal(SIGPIPE, SIG_IGN);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot create a pipe for ffmpeg");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  // ffmpeg's complaints go to an unlinked scratch file, not our stderr: a failure is reported
  // once, by us, with ffmpeg's last line as the reason when the disk's state does not say it.
  ffmpeg_log_ = std::tmpfile();
  if (ffmpeg_log_) {
    ::fcntl(fileno(ffmpeg_log_), F_SETFD, FD_CLOEXEC);  // ffmpeg gets it as stderr only
    posix_spawn_file_actions_adddup2(&actions, fileno(ffmpeg_log_), STDERR_FILENO);
  }
  const std::vector<std::string> arguments = ffmpeg_arguments(partial_path(path_), width_px, height_px, fps);
  std::vector<char*> argv;
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int spawned = posix_spawnp(&ffmpeg_, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (spawned != 0) {
    ::close(fds[1]);
    if (ffmpeg_log_) std::fclose(ffmpeg_log_);
    throw std::runtime_error("cannot start ffmpeg for " + path_.string() + " (is Debian's ffmpeg installed?)");
  }
  pipe_ = fdopen(fds[1], "wb");
}

std::string VideoWriter::failure(const std::string& what) const {
  // The disk's state says most (full, read-only); else ffmpeg's own last line.
  std::string reason = disk_problem(partial_path(path_));
  if (reason.empty() && ffmpeg_log_) {
    std::rewind(ffmpeg_log_);
    char line[512];
    while (std::fgets(line, sizeof line, ffmpeg_log_))
      if (line[0] != '\n') reason = line;
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r')) reason.pop_back();
    if (!reason.empty()) reason = "ffmpeg: " + reason;
  }
  return "cannot write " + partial_path(path_).string() + ": " + what + (reason.empty() ? "" : " (" + reason + ")");
}

VideoWriter::~VideoWriter() {
  // Destroyed by an error rather than closed: ffmpeg finishes the fragments it has (the file
  // plays), but it keeps the .part name, since the run it belongs to did not finish.
  if (std::uncaught_exceptions() > uncaught_at_start_) keep_partial_ = true;
  try {
    close();
  } catch (const std::exception&) {
    // a destructor must not throw; close() reports failures to callers that call it
  }
  if (ffmpeg_log_) std::fclose(ffmpeg_log_);
}

void VideoWriter::write(const Image8u3& bgr_frame) {
  if (!pipe_) throw std::runtime_error("write after close: " + path_.string());
  if (bgr_frame.width_px() != width_px_ || bgr_frame.height_px() != height_px_)
    throw std::invalid_argument("video frame must be of the writer's size");
  const Image8u3 frame = bgr_frame.is_packed() ? bgr_frame : bgr_frame.clone();
  if (std::fwrite(frame.data(), 1, frame.value_count(), pipe_) != frame.value_count()) {
    keep_partial_ = true;  // whatever ffmpeg made of it, this video is not whole
    throw std::runtime_error(failure("ffmpeg stopped taking frames"));
  }
  ++frames_;
}

void VideoWriter::close() {
  if (!pipe_) return;
  // End of input: ffmpeg writes the last fragment and exits.
  std::fclose(pipe_);
  pipe_ = nullptr;
  int status = 0;
  waitpid(ffmpeg_, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(failure("ffmpeg failed"));
  if (!keep_partial_) std::filesystem::rename(partial_path(path_), path_);
}

}  // namespace avt
