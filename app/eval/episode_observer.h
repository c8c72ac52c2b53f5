#pragma once
// The per-step observer of one evaluation episode: it counts the agent's actions per phase
// and, when asked, records the trace for the plots, the frames of the strip and a video.
#include <filesystem>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "agents/agent.h"
#include "app/common/action_statistics.h"
#include "app/eval/results_csv.h"
#include "engine/env/environment.h"
#include "engine/env/observer_camera.h"
#include "engine/image/image.h"
#include "engine/io/video_writer.h"

namespace avt {

// What an episode records besides its result row.
struct EpisodeRecording {
  bool trace = false;           // per-step time, error and positions (traces.csv, plots)
  bool strip = false;           // annotated frames for the Fig. 12-style strip
  std::filesystem::path video;  // MP4 of the chaser and observer views ("" for none)
};

class EpisodeObserver {
 public:
  // `trace` names the episode (index and label); the video, if any, is opened here.
  EpisodeObserver(const EpisodeRecording& recording, EpisodeTrace trace, const Agent& agent, Environment& env);

  // The StepObserver of run_headless_episode: the reset (no command), then every step.
  void operator()(const StepResult& r, const ChaserCommand* command);
  // Finishes the video file (also when the episode was interrupted).
  void close();

  const ActionStatistics& actions() const { return actions_; }
  EpisodeTrace& trace() { return trace_; }
  // `frames` strip frames spread evenly over the candidates (none without a strip).
  std::vector<cv::Mat> strip(int frames) const;

 private:
  EpisodeRecording recording_;
  EpisodeTrace trace_;
  const Agent& agent_;
  const Environment& env_;  // the episode's environment: its state lights the video's observer
  ActionStatistics actions_;
  std::vector<cv::Mat> strip_candidates_;
  std::unique_ptr<ObserverCamera> observer_;  // the video's third-person half
  std::unique_ptr<VideoWriter> video_;
  Image8u3 video_frame_;  // BGR
};

}  // namespace avt
