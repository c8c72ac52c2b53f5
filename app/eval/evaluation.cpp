#include "app/eval/evaluation.h"

#include <fstream>
#include <sstream>

#include <chrono>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "agents/registry.h"
#include "app/cli/interrupt.h"
#include "app/cli/progress_line.h"
#include "app/cli/video_frame.h"
#include "app/eval/episode_runner.h"
#include "app/eval/perturbation_list.h"
#include "app/report/eval_plots.h"
#include "app/report/eval_report.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/io/video_writer.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

constexpr int kQuickRepeats = 2;
constexpr int kQuickMaxSteps = 300;
constexpr int kStripEvery = 10;   // steps between candidate strip frames
constexpr int kStripFrames = 6;   // frames in the Fig. 12-style strip

ActuatorMode parse_actuator(const std::string& name) {
  if (name == "force") return ActuatorMode::Force;
  if (name == "velocity") return ActuatorMode::Velocity;
  if (name == "position") return ActuatorMode::Position;
  throw InputError("command line", "--actuator", "must be force, velocity or position (got \"" + name + "\")");
}

std::vector<std::string> chosen_targets(const EvalOptions& o) {
  const TargetLibrary& library = TargetLibrary::shipped();
  std::vector<std::string> names;
  if (!o.targets.empty()) {
    std::stringstream stream(o.targets);
    std::string name;
    while (std::getline(stream, name, ','))
      if (!library.find(name))
        throw InputError("command line", "--targets", "unknown model \"" + name + "\" (library: " + library.names() + ")");
      else
        names.push_back(name);
    return names;
  }
  if (o.split != "eval" && o.split != "train" && o.split != "all")
    throw InputError("command line", "--split", "must be eval, train or all (got \"" + o.split + "\")");
  for (const LibraryEntry& entry : library.split(o.split)) names.push_back(entry.name);
  return names;
}

std::vector<std::string> results_header() {
  return {"target", "repeat", "seed", "length", "return", "decisions_per_s", "env_steps_per_s",
          "terminated", "truncated", "collisions"};
}

std::vector<std::string> results_cells(const EpisodeRow& r) {
  return {r.target, std::to_string(r.repeat), std::to_string(r.seed), std::to_string(r.length),
          csv_number(r.episode_return), csv_number(r.decisions_per_s), csv_number(r.env_steps_per_s),
          r.terminated ? "1" : "0", r.truncated ? "1" : "0", std::to_string(r.collisions)};
}

// The chaser camera frame with the agent's box (green) and the true box (red), for the strip.
cv::Mat annotated_frame(const StepResult& r, const AgentTelemetry& telemetry) {
  cv::Mat frame = r.observation.rgb.clone();
  if (!r.info.bbox.empty()) cv::rectangle(frame, r.info.bbox, cv::Scalar(230, 60, 60), 1);
  if (telemetry.box.area() > 0)
    cv::rectangle(frame, cv::Rect(telemetry.box), telemetry.tracker_ok ? cv::Scalar(60, 230, 60) : cv::Scalar(230, 230, 60), 2);
  cv::putText(frame, "t=" + std::to_string(r.observation.step), cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  return frame;
}

}  // namespace

std::uint64_t episode_seed(std::uint64_t base, std::size_t target_index, int repeat) {
  return base * 1000003ULL + target_index * 1000ULL + static_cast<std::uint64_t>(repeat);
}

std::vector<EpisodeRow> read_results_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "results", "cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<EpisodeRow> rows;
  // Columns in results_header() order; cells hold no commas (names, numbers, flags).
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
    if (cells.size() != results_header().size())
      throw InputError(path.string(), "line " + std::to_string(number), "has " + std::to_string(cells.size()) + " cells");
    try {
      rows.push_back({cells[0], std::stoi(cells[1]), std::stoull(cells[2]), std::stoi(cells[3]), std::stod(cells[4]),
                      std::stod(cells[5]), std::stod(cells[6]), cells[7] == "1", cells[8] == "1", std::stoi(cells[9])});
    } catch (const std::exception&) {
      throw InputError(path.string(), "line " + std::to_string(number), "holds a cell that is not a number");
    }
  }
  return rows;
}

EvalResult run_evaluation(EvalOptions o) {
  if (o.quick) {
    o.repeats = std::min(o.repeats, kQuickRepeats);
    o.max_steps = o.max_steps > 0 ? std::min(o.max_steps, kQuickMaxSteps) : kQuickMaxSteps;
  }
  if (o.repeats < 1) throw InputError("command line", "--repeats", "must be at least 1");
  SceneSpec base = load_scene(o.scene);
  base.chaser.actuator = parse_actuator(o.actuator);
  base.perturbations = parse_perturbations(o.perturb, base.perturbations);
  if (o.max_steps > 0) base.episode.max_steps = o.max_steps;
  const std::vector<std::string> targets = chosen_targets(o);
  std::unique_ptr<Agent> agent = make_agent(o.agent);  // validates the spec before any work

  EvalResult result;
  result.options = o;
  result.agent_name = agent->name();
  result.perturbations = describe_perturbations(base.perturbations);
  result.planned_episodes = static_cast<int>(targets.size()) * o.repeats;
  const std::filesystem::path out(o.out);
  std::filesystem::create_directories(out);
  install_interrupt_handler();

  CsvWriter results(out / "results.csv", results_header());
  ProgressLine progress("eval " + o.agent + " " + o.actuator, result.planned_episodes, "episodes");
  const auto t0 = std::chrono::steady_clock::now();
  int episode_index = 0;
  for (std::size_t t = 0; t < targets.size() && !interrupted(); ++t) {
    SceneSpec scene = base;
    scene.name = base.name + "_" + targets[t];
    scene.targets.resize(1);
    scene.targets[0].model = targets[t];
    scene.targets[0].mesh_path.clear();
    Environment env(scene);
    for (int repeat = 0; repeat < o.repeats && !interrupted(); ++repeat, ++episode_index) {
      const std::uint64_t seed = episode_seed(o.seed, t, repeat);
      // Optional per-episode extras: a trace for the plots, the strip frames, a video.
      const bool traced = episode_index < o.plot_episodes;
      const bool strip = episode_index == 0;
      std::unique_ptr<VideoWriter> video;
      if (o.video_every > 0 && episode_index % o.video_every == 0) {
        std::filesystem::create_directories(out / "videos");
        const int side = env.observer_intrinsics().height_px;
        video = std::make_unique<VideoWriter>(
            out / "videos" / (targets[t] + "_r" + std::to_string(repeat) + ".mp4"), cv::Size(2 * side, side), 10.0);
      }
      EpisodeTrace trace;
      trace.label = targets[t] + " #" + std::to_string(repeat);
      std::vector<cv::Mat> strip_candidates;
      cv::Mat video_frame;
      const auto observe = [&](const StepResult& r, const ChaserCommand*) {
        if (traced) {
          trace.time_s.push_back(r.observation.time_s);
          trace.error_m.push_back(r.info.error_m);
          trace.chaser_I.push_back(r.info.chaser.p_I_m);
          trace.target_I.push_back(r.info.targets[0].p_I_m);
        }
        if (strip && r.observation.step % kStripEvery == 0) strip_candidates.push_back(annotated_frame(r, agent->telemetry()));
        if (video) {
          const FrameOverlay overlay{r.observation.step, r.reward, r.info.error_m, r.info.in_view, agent->name()};
          compose_video_frame(r.observation.rgb, env.render_observer().rgb, overlay, video_frame);
          video->write(video_frame);
        }
      };
      const EpisodeStats stats = run_episode(env, *agent, seed, scene.episode.max_steps, observe);
      if (video) video->close();
      if (stats.interrupted) break;  // an unfinished episode is not a result
      EpisodeRow row{targets[t], repeat, seed, stats.length, stats.episode_return, stats.decisions_per_s(),
                     stats.env_steps_per_s(), stats.terminated, stats.truncated, stats.collisions};
      results.write_row(results_cells(row));
      result.rows.push_back(row);
      if (traced) result.traces.push_back(std::move(trace));
      for (int k = 0; strip && k < kStripFrames && !strip_candidates.empty(); ++k)
        result.frame_strip.push_back(strip_candidates[k * (strip_candidates.size() - 1) / (kStripFrames - 1)]);
      if (!o.quiet) {
        char extra[96];
        const Aggregate so_far = aggregate(result.rows);
        std::snprintf(extra, sizeof extra, "AEL %.1f AER %.1f", so_far.ael, so_far.aer);
        progress.update(static_cast<long>(result.rows.size()), extra);
      }
    }
  }
  progress.finish();
  results.close();
  result.interrupted = interrupted();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_eval_summary(result, out / "summary.json");
  write_eval_plots(result, out);
  write_eval_report(result, out / "report.md");
  return result;
}

}  // namespace avt
