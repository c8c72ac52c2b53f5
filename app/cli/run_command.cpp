#include "app/cli/run_command.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/common/action_statistics.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "app/common/trajectory_log.h"
#include "app/common/video_frame.h"
#include "app/common/episode_runner.h"
#include "app/report/action_histogram_plot.h"
#include "engine/env/environment.h"
#include "engine/env/observer_camera.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/video_writer.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {
constexpr double kVideoFps = 10.0;  // one frame per 0.1 s control step: real time
}

void add_run_command(CLI::App& app, RunOptions& o) {
  CLI::App* run = app.add_subcommand(
      "run", "Run one episode headless: video.mp4, trajectory.csv, actions.csv, actions.png, summary.json");
  run->add_option("scene", o.scene, "Scene file (JSON, see docs/scene-format.md)")->required();
  run->add_option("--agent", o.agent, "Agent spec: " + agent_specs_help())->capture_default_str();
  run->add_option("--seed", o.seed, "Episode seed (default: the scene's seed)")->check(CLI::NonNegativeNumber);
  run->add_option("--steps", o.steps, "Stop after this many steps (default: the scene's max_steps)")
      ->check(CLI::Range(0, 100000000));
  run->add_option("--out", o.out, "Output folder")->capture_default_str();
  run->add_flag("!--no-video", o.video, "Skip video.mp4 (faster)");
  run->add_flag("--allow-mismatch", o.allow_mismatch,
                "Run an agent built for another actuator or camera than the scene's (logged in summary.json)");
}

namespace {

// summary.json: what ran, how it ended and how fast, written atomically.
void write_run_summary(const RunOptions& o, std::uint64_t seed, const EpisodeStats& stats, int video_frames,
                       const ActionStatistics& actions, const std::vector<std::string>& mismatches,
                       const std::filesystem::path& path) {
  nlohmann::json summary = {
      {"scene", o.scene},
      {"agent", o.agent},
      {"seed", seed},
      {"steps", stats.length},
      {"return", stats.episode_return},
      {"terminated", stats.terminated},
      {"truncated", stats.truncated},
      {"interrupted", stats.interrupted},
      {"collision_steps", stats.collisions},
      {"delta_v_mps", stats.delta_v_mps},
      {"propellant_kg", stats.propellant_kg},
      {"pointing_error_deg", stats.pointing_error_deg},
      {"env_steps_per_s", stats.env_steps_per_s()},
      {"agent_decisions_per_s", stats.decisions_per_s()},
      {"video_frames", video_frames},
      {"actions", actions.summary()},
  };
  if (!mismatches.empty()) summary["allowed_mismatches"] = mismatches;
  write_file_atomically(path, summary.dump(2) + "\n");
}

}  // namespace

int run_command(const RunOptions& o) {
  SceneSpec scene = load_scene(o.scene);
  std::unique_ptr<Agent> agent = make_agent(o.agent);
  // A model that does not fit the scene is refused before any output (agents/agent_fit.h).
  const std::vector<std::string> mismatches = check_agent_fits(*agent, scene, o.allow_mismatch);
  const std::uint64_t seed = o.seed.value_or(scene.seed);
  const int max_steps = o.steps > 0 ? std::min(o.steps, scene.episode.max_steps) : scene.episode.max_steps;
  const std::filesystem::path out(o.out);
  if (o.out.empty() || (std::filesystem::exists(out) && !std::filesystem::is_directory(out)))
    throw InputError("command line", "--out", "must name a folder (got \"" + o.out + "\")");

  Environment env(scene);
  create_output_folder(out);
  install_interrupt_handler();
  std::unique_ptr<VideoWriter> video;
  std::unique_ptr<ObserverCamera> observer;  // the video's third-person half
  if (o.video) {
    observer = std::make_unique<ObserverCamera>(env.world());
    const int side = env.world()->observer_intrinsics().height_px;
    video = std::make_unique<VideoWriter>(out / "video.mp4", 2 * side, side, kVideoFps);
  }
  TrajectoryLog trajectory(out / "trajectory.csv");
  ProgressLine progress("run " + scene.name, max_steps, "steps");
  Image8u3 frame;  // BGR
  double running_return = 0;
  ActionStatistics actions;
  // Every step goes to the CSV (flushed), the action statistics and, when asked, the video.
  const auto record = [&](const StepResult& r, const ChaserCommand* command) {
    trajectory.write(r, command ? command->action : -1);
    if (command) actions.record(r, command->action);
    else actions.start_episode(r);
    if (video) {
      const FrameOverlay overlay{r.observation.step, r.reward, r.info.error_m, r.info.in_view, agent->name()};
      compose_video_frame(r.observation.rgb, observer->render(r.info, env.state()).rgb, overlay, frame);
      video->write(frame);
    }
    if (!command) return;
    running_return += r.reward;
    char extra[64];
    std::snprintf(extra, sizeof extra, "return %.1f", running_return);
    progress.update(r.observation.step, extra);
  };
  const EpisodeStats stats = run_headless_episode(env, *agent, seed, max_steps, record);
  progress.finish();
  if (video) video->close();
  trajectory.close();
  // The same statistics the studio shows: per phase, in actions.csv and actions.png.
  actions.write_csv(out / "actions.csv");
  if (actions.steps() > 0)
    plot_action_histogram(actions, scene.name + ": actions of " + o.agent + " (seed " + std::to_string(seed) + ")",
                          out / "actions.png");

  write_run_summary(o, seed, stats, video ? video->frames_written() : 0, actions, mismatches, out / "summary.json");
  std::printf("%s: %d steps, return %.2f, %s, delta-v %.3f m/s, propellant %.4f kg, pointing error %.2f deg, "
              "%.0f env steps/s -> %s\n",
              scene.name.c_str(), stats.length, stats.episode_return,
              stats.terminated ? "terminated" : (stats.truncated ? "truncated" : "stopped"), stats.delta_v_mps,
              stats.propellant_kg, stats.pointing_error_deg, stats.env_steps_per_s(), out.string().c_str());
  return stats.interrupted ? kExitInterrupted : 0;
}

}  // namespace avt
