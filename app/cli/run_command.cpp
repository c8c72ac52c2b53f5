#include "app/cli/run_command.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "agents/registry.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_line.h"
#include "app/cli/trajectory_log.h"
#include "app/cli/video_frame.h"
#include "engine/env/environment.h"
#include "engine/io/atomic_file.h"
#include "engine/io/video_writer.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {
constexpr double kVideoFps = 10.0;  // one frame per 0.1 s control step: real time
}

void add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* run = app.add_subcommand("run", "Run one episode headless: video.mp4, trajectory.csv, summary.json");
  run->add_option("scene", o.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  run->add_option("--agent", o.agent, "Agent spec: " + agent_specs_help())->capture_default_str();
  run->add_option("--seed", o.seed, "Episode seed (default: the scene's seed)");
  run->add_option("--steps", o.steps, "Stop after this many steps (default: the scene's max_steps)")
      ->check(CLI::Range(0, 100000000));
  run->add_option("--out", o.out, "Output folder")->capture_default_str();
  run->add_flag("!--no-video", o.video, "Skip video.mp4 (faster)");
}

int run_command(const RunOptions& o) {
  SceneSpec scene = load_scene(o.scene);
  std::unique_ptr<Agent> agent = make_agent(o.agent);
  const std::uint64_t seed = o.seed.value_or(scene.seed);
  const int max_steps = o.steps > 0 ? std::min(o.steps, scene.episode.max_steps) : scene.episode.max_steps;
  std::filesystem::create_directories(o.out);
  const std::filesystem::path out(o.out);

  Environment env(scene);
  install_interrupt_handler();
  const StepResult* result = &env.reset(seed);
  agent->reset(make_agent_context(scene, env.intrinsics(), seed));

  std::unique_ptr<VideoWriter> video;
  cv::Mat frame;
  const auto write_frame = [&] {
    if (!video) return;
    const FrameOverlay overlay{result->observation.step, result->reward, result->info.error_m, result->info.in_view,
                               agent->name()};
    compose_video_frame(result->observation.rgb, env.render_observer().rgb, overlay, frame);
    video->write(frame);
  };
  if (o.video) {
    const int side = env.observer_intrinsics().height_px;
    video = std::make_unique<VideoWriter>(out / "video.mp4", cv::Size(2 * side, side), kVideoFps);
  }
  TrajectoryLog trajectory(out / "trajectory.csv");
  trajectory.write(*result, -1);
  write_frame();

  // The loop: agent decides, environment steps; only env.step() counts toward steps/s.
  ProgressLine progress("run " + scene.name, max_steps, "steps");
  double env_seconds = 0, episode_return = 0;
  int steps = 0;
  while (steps < max_steps && !result->terminated && !result->truncated && !interrupted()) {
    const ChaserCommand command = agent->act(result->observation);
    const auto t0 = std::chrono::steady_clock::now();
    result = &env.step(command);
    env_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++steps;
    episode_return += result->reward;
    trajectory.write(*result, command.action);
    write_frame();
    char extra[64];
    std::snprintf(extra, sizeof extra, "return %.1f", episode_return);
    progress.update(steps, extra);
  }
  progress.finish();
  if (video) video->close();
  trajectory.close();

  const nlohmann::json summary = {
      {"scene", o.scene},
      {"agent", o.agent},
      {"seed", seed},
      {"steps", steps},
      {"return", episode_return},
      {"terminated", result->terminated},
      {"truncated", result->truncated},
      {"interrupted", interrupted()},
      {"env_steps_per_s", env_seconds > 0 ? steps / env_seconds : 0.0},
      {"video_frames", video ? video->frames_written() : 0},
  };
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
  std::printf("%s: %d steps, return %.2f, %s, %.0f env steps/s -> %s\n", scene.name.c_str(), steps, episode_return,
              result->terminated ? "terminated" : (result->truncated ? "truncated" : "stopped"),
              env_seconds > 0 ? steps / env_seconds : 0.0, out.string().c_str());
  return interrupted() ? 130 : 0;
}

}  // namespace avt
