#include "app/eval/episode_observer.h"

#include <opencv2/imgproc.hpp>

#include "app/common/video_frame.h"
#include "engine/image/cv_image.h"
#include "engine/io/atomic_file.h"

namespace avt {

namespace {

constexpr int kStripEvery = 10;  // steps between candidate strip frames
constexpr double kVideoFps = 10.0;

// The chaser camera frame with the agent's box (green) and the true box (red), for the strip.
cv::Mat annotated_frame(const StepResult& r, const AgentTelemetry& telemetry) {
  cv::Mat frame = cv_view(r.observation.rgb).clone();
  if (!r.info.bbox.empty()) cv::rectangle(frame, to_cv(r.info.bbox), cv::Scalar(230, 60, 60), 1);
  if (telemetry.box.area() > 0)
    cv::rectangle(frame, cv::Rect(telemetry.box), telemetry.tracker_ok ? cv::Scalar(60, 230, 60) : cv::Scalar(230, 230, 60), 2);
  cv::putText(frame, "t=" + std::to_string(r.observation.step), cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return frame;
}

}  // namespace

EpisodeObserver::EpisodeObserver(const EpisodeRecording& recording, EpisodeTrace trace, const Agent& agent,
                                 Environment& env)
    : recording_(recording), trace_(std::move(trace)), agent_(agent), env_(env) {
  // The video shows the chaser's view and the observer's side by side.
  if (recording_.video.empty()) return;
  create_output_folder(recording_.video.parent_path());
  observer_ = std::make_unique<ObserverCamera>(env.world());
  const int side = env.world()->observer_intrinsics().height_px;
  video_ = std::make_unique<VideoWriter>(recording_.video, 2 * side, side, kVideoFps);
}

void EpisodeObserver::operator()(const StepResult& r, const ChaserCommand* command) {
  // Every decision counts in its phase; the reset starts the approach phase.
  if (command)
    actions_.record(r, command->action);
  else
    actions_.start_episode(r);
  if (recording_.trace) {
    trace_.time_s.push_back(r.observation.time_s);
    trace_.error_m.push_back(r.info.error_m);
    trace_.chaser_I.push_back(r.info.chaser.p_I_m);
    trace_.target_I.push_back(r.info.targets[0].p_I_m);
  }
  if (recording_.strip && r.observation.step % kStripEvery == 0)
    strip_candidates_.push_back(annotated_frame(r, agent_.telemetry()));
  if (video_) {
    const FrameOverlay overlay{r.observation.step, r.reward, r.info.error_m, r.info.in_view, agent_.name()};
    compose_video_frame(r.observation.rgb, observer_->render(r.info, env_.state()).rgb, overlay, video_frame_);
    video_->write(video_frame_);
  }
}

void EpisodeObserver::close() {
  if (video_) video_->close();
}

std::vector<cv::Mat> EpisodeObserver::strip(int frames) const {
  std::vector<cv::Mat> chosen;
  for (int k = 0; recording_.strip && k < frames && !strip_candidates_.empty(); ++k)
    chosen.push_back(strip_candidates_[k * (strip_candidates_.size() - 1) / (frames - 1)]);
  return chosen;
}

}  // namespace avt
