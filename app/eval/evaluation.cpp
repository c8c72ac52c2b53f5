#include "app/eval/evaluation.h"

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "app/common/video_frame.h"
#include "app/common/episode_runner.h"
#include "app/eval/perturbation_list.h"
#include "app/eval/eval_plots.h"
#include "app/eval/eval_report.h"
#include "engine/image/cv_image.h"
#include "engine/io/atomic_file.h"
#include "engine/io/csv_writer.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/io/video_writer.h"
#include "engine/env/episode_seeds.h"
#include "engine/env/observer_camera.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/enum_names.h"

namespace avt {

namespace {

constexpr int kQuickRepeats = 2;
constexpr int kQuickMaxSteps = 300;
constexpr int kStripEvery = 10;   // steps between candidate strip frames
constexpr int kStripFrames = 6;   // frames in the Fig. 12-style strip

// The cells of one CSV line (cells hold no commas: names, numbers, flags).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream split(line);
  for (std::string cell; std::getline(split, cell, ',');) cells.push_back(cell);
  return cells;
}

std::vector<std::string> traces_header() {
  return {"episode", "label", "time_s", "error_m", "chaser_x_m", "chaser_y_m", "chaser_z_m",
          "target_x_m", "target_y_m", "target_z_m"};
}

// One results.csv line's cells as an episode; nullopt when they do not form one.
// results.csv: ten columns of the episode, then (since the action statistics) the count of
// each action in each phase; files of ten columns are read with zero counts.
constexpr std::size_t kEpisodeColumns = 10;
constexpr std::size_t kActionColumns = static_cast<std::size_t>(kPhaseCount * kActionCount);

std::optional<EpisodeRow> parse_result_cells(const std::vector<std::string>& cells) {
  if (cells.size() != kEpisodeColumns && cells.size() != kEpisodeColumns + kActionColumns) return std::nullopt;
  try {
    EpisodeRow row{cells[0], std::stoi(cells[1]), std::stoull(cells[2]), std::stoi(cells[3]), std::stod(cells[4]),
                   std::stod(cells[5]), std::stod(cells[6]), cells[7] == "1", cells[8] == "1", std::stoi(cells[9]), {}};
    if (cells.size() > kEpisodeColumns)
      for (int p = 0; p < kPhaseCount; ++p)
        for (int a = 0; a < kActionCount; ++a)
          row.action_counts[p][a] = std::stoi(cells[kEpisodeColumns + static_cast<std::size_t>(p * kActionCount + a)]);
    return row;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// Episodes a killed or interrupted run left in `out` (results.csv, or the .part.csv a kill
// leaves), keyed by (target, repeat). Reading stops at a line the kill cut off.
std::map<std::pair<std::string, int>, EpisodeRow> earlier_rows(const std::filesystem::path& out) {
  std::map<std::pair<std::string, int>, EpisodeRow> rows;
  for (const std::filesystem::path& path : {partial_path(out / "results.csv"), out / "results.csv"}) {
    std::ifstream in(path);
    std::string line;
    for (std::getline(in, line); std::getline(in, line);) {
      const std::optional<EpisodeRow> row = parse_result_cells(csv_cells(line));
      if (!row) break;
      rows[{row->target, row->repeat}] = *row;
    }
    if (!rows.empty()) break;
  }
  return rows;
}

}  // namespace

std::vector<std::string> evaluation_targets(const EvalOptions& o) {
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

std::string evaluation_fingerprint(const EvalOptions& requested) {
  const EvalOptions o = resolved_options(requested);
  const std::string model = o.agent.rfind("dqn:", 0) == 0 ? file_bytes(o.agent.substr(4)) : "";
  const nlohmann::json inputs = {{"agent", o.agent},       {"actuator", o.actuator}, {"split", o.split},
                                 {"targets", o.targets},   {"repeats", o.repeats},   {"perturb", o.perturb},
                                 {"seed", o.seed},         {"max_steps", o.max_steps}, {"quick", o.quick},
                                 {"scene", stable_digest(file_bytes(o.scene))}, {"model", stable_digest(model)}};
  return stable_digest(inputs.dump());
}

long episode_unit(const EvalOptions& o, std::size_t target_index, int repeat) {
  return o.unit_offset + static_cast<long>(target_index) * o.repeats + repeat;
}

namespace {

std::vector<std::string> results_header() {
  std::vector<std::string> header = {"target", "repeat", "seed", "length", "return", "decisions_per_s",
                                     "env_steps_per_s", "terminated", "truncated", "collisions"};
  for (int p = 0; p < kPhaseCount; ++p)
    for (int a = 0; a < kActionCount; ++a)
      header.push_back(std::string(to_string(static_cast<EpisodePhase>(p))) + "_a" + std::to_string(a));
  return header;
}

std::vector<std::string> results_cells(const EpisodeRow& r) {
  std::vector<std::string> cells = {r.target, std::to_string(r.repeat), std::to_string(r.seed), std::to_string(r.length),
                                    csv_number(r.episode_return), csv_number(r.decisions_per_s),
                                    csv_number(r.env_steps_per_s), r.terminated ? "1" : "0", r.truncated ? "1" : "0",
                                    std::to_string(r.collisions)};
  for (const auto& phase : r.action_counts)
    for (int n : phase) cells.push_back(std::to_string(n));
  return cells;
}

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

std::vector<EpisodeRow> read_results_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "results", "cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<EpisodeRow> rows;
  // Columns in results_header() order.
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = csv_cells(line);
    if (cells.size() != kEpisodeColumns && cells.size() != kEpisodeColumns + kActionColumns)
      throw InputError(path.string(), "line " + std::to_string(number), "has " + std::to_string(cells.size()) + " cells");
    const std::optional<EpisodeRow> row = parse_result_cells(cells);
    if (!row) throw InputError(path.string(), "line " + std::to_string(number), "holds a cell that is not a number");
    rows.push_back(*row);
  }
  return rows;
}

void write_traces_csv(const std::vector<EpisodeTrace>& traces, const std::filesystem::path& path) {
  CsvWriter csv(path, traces_header());
  for (const EpisodeTrace& t : traces)
    for (std::size_t k = 0; k < t.time_s.size(); ++k)
      csv.write_row({std::to_string(t.episode), t.label, csv_number(t.time_s[k]), csv_number(t.error_m[k]),
                     csv_number(t.chaser_I[k].x()), csv_number(t.chaser_I[k].y()), csv_number(t.chaser_I[k].z()),
                     csv_number(t.target_I[k].x()), csv_number(t.target_I[k].y()), csv_number(t.target_I[k].z())});
  csv.close();
}

std::vector<EpisodeTrace> read_traces_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "traces", "cannot be read");
  std::string line;
  std::getline(in, line);
  std::vector<EpisodeTrace> traces;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> c = csv_cells(line);
    if (c.size() != traces_header().size())
      throw InputError(path.string(), "line " + std::to_string(number), "has " + std::to_string(c.size()) + " cells");
    try {
      const int episode = std::stoi(c[0]);
      if (traces.empty() || traces.back().episode != episode) traces.push_back(EpisodeTrace{episode, c[1], {}, {}, {}, {}});
      EpisodeTrace& t = traces.back();
      t.time_s.push_back(std::stod(c[2]));
      t.error_m.push_back(std::stod(c[3]));
      t.chaser_I.emplace_back(std::stod(c[4]), std::stod(c[5]), std::stod(c[6]));
      t.target_I.emplace_back(std::stod(c[7]), std::stod(c[8]), std::stod(c[9]));
    } catch (const std::exception&) {
      throw InputError(path.string(), "line " + std::to_string(number), "holds a cell that is not a number");
    }
  }
  return traces;
}

EvalOptions resolved_options(EvalOptions o) {
  if (o.quick) {
    o.repeats = std::min(o.repeats, kQuickRepeats);
    o.max_steps = o.max_steps > 0 ? std::min(o.max_steps, kQuickMaxSteps) : kQuickMaxSteps;
  }
  return o;
}

void write_results_csv(const std::vector<EpisodeRow>& rows, const std::filesystem::path& path) {
  CsvWriter csv(path, results_header());
  for (const EpisodeRow& row : rows) csv.write_row(results_cells(row));
  csv.close();
}

EvalResult run_evaluation(EvalOptions o) {
  std::unique_ptr<Agent> agent = make_agent(o.agent);  // validates the spec before any work
  return run_evaluation(o, *agent);
}

EvalResult run_evaluation(EvalOptions o, Agent& agent_ref) {
  o = resolved_options(o);
  if (o.repeats < 1) throw InputError("command line", "--repeats", "must be at least 1");
  SceneSpec base = load_scene(o.scene);
  base.chaser.actuator = parse_actuator(o.actuator, "command line", "--actuator");
  base.perturbations = parse_perturbations(o.perturb, base.perturbations);
  if (o.max_steps > 0) base.episode.max_steps = o.max_steps;
  const std::vector<std::string> targets = evaluation_targets(o);
  Agent* const agent = &agent_ref;
  // A model that does not fit the scene is refused before any work (agents/agent_fit.h).
  const std::vector<std::string> mismatches = check_agent_fits(*agent, base, o.allow_mismatch);

  EvalResult result;
  result.allowed_mismatches = mismatches;
  result.options = o;
  result.agent_name = agent->name();
  result.perturbations = describe_perturbations(base.perturbations);
  for (std::size_t t = 0; t < targets.size(); ++t)
    for (int repeat = 0; repeat < o.repeats; ++repeat) result.planned_episodes += o.shard.owns(episode_unit(o, t, repeat));
  const std::filesystem::path out(o.out);
  create_output_folder(out);
  install_interrupt_handler();

  // Resuming: episodes already finished with the same seeds are kept, except those the plots
  // and the frame strip trace, which are cheap to rerun and deterministic.
  // protocol.json names the inputs, so a resume never mixes in episodes of other options.
  const std::string fingerprint = evaluation_fingerprint(o);
  const std::filesystem::path protocol = out / "protocol.json";
  std::map<std::pair<std::string, int>, EpisodeRow> kept;
  const nlohmann::json earlier_protocol = nlohmann::json::parse(file_bytes(protocol), nullptr, false);
  if (o.resume && earlier_protocol.is_object() && earlier_protocol.value("fingerprint", "") == fingerprint)
    kept = earlier_rows(out);
  write_file_atomically(protocol, nlohmann::json{{"fingerprint", fingerprint}}.dump() + "\n");
  int reused = 0;  // episodes taken from the earlier run
  CsvWriter results(out / "results.csv", results_header());
  ProgressLine progress("eval " + o.agent + " " + o.actuator, result.planned_episodes, "episodes");
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t t = 0; t < targets.size() && !interrupted(); ++t) {
    SceneSpec scene = base;
    scene.name = base.name + "_" + targets[t];
    scene.targets.resize(1);
    scene.targets[0].model = targets[t];
    scene.targets[0].mesh_path.clear();
    std::unique_ptr<Environment> env_holder;  // built on this target's first owned episode
    for (int repeat = 0; repeat < o.repeats && !interrupted(); ++repeat) {
      if (!o.shard.owns(episode_unit(o, t, repeat))) continue;
      const int episode_index = static_cast<int>(t) * o.repeats + repeat;
      const std::uint64_t seed = evaluation_seed(o.seed, t, repeat);
      // Optional per-episode extras: a trace for the plots, the strip frames, a video.
      const bool traced = episode_index < o.plot_episodes;
      const bool strip = episode_index == 0;
      if (const auto earlier = kept.find({targets[t], repeat});
          earlier != kept.end() && earlier->second.seed == seed && !traced && !strip) {
        results.write_row(results_cells(earlier->second));
        result.rows.push_back(earlier->second);
        ++reused;
        continue;
      }
      if (!env_holder) env_holder = std::make_unique<Environment>(scene);
      Environment& env = *env_holder;
      std::unique_ptr<VideoWriter> video;
      std::unique_ptr<ObserverCamera> observer;  // the video's third-person half
      if (o.video_every > 0 && episode_index % o.video_every == 0) {
        create_output_folder(out / "videos");
        observer = std::make_unique<ObserverCamera>(env.world());
        const int side = env.world()->observer_intrinsics().height_px;
        video = std::make_unique<VideoWriter>(
            out / "videos" / (targets[t] + "_r" + std::to_string(repeat) + ".mp4"), 2 * side, side, 10.0);
      }
      EpisodeTrace trace;
      trace.episode = episode_index;
      trace.label = targets[t] + " #" + std::to_string(repeat);
      std::vector<cv::Mat> strip_candidates;
      Image8u3 video_frame;  // BGR
      ActionStatistics actions;  // this episode's decisions, per phase
      const auto observe = [&](const StepResult& r, const ChaserCommand* command) {
        if (command)
          actions.record(r, command->action);
        else
          actions.start_episode(r);
        if (traced) {
          trace.time_s.push_back(r.observation.time_s);
          trace.error_m.push_back(r.info.error_m);
          trace.chaser_I.push_back(r.info.chaser.p_I_m);
          trace.target_I.push_back(r.info.targets[0].p_I_m);
        }
        if (strip && r.observation.step % kStripEvery == 0) strip_candidates.push_back(annotated_frame(r, agent->telemetry()));
        if (video) {
          const FrameOverlay overlay{r.observation.step, r.reward, r.info.error_m, r.info.in_view, agent->name()};
          compose_video_frame(r.observation.rgb, observer->render(r.info).rgb, overlay, video_frame);
          video->write(video_frame);
        }
      };
      const EpisodeStats stats = run_headless_episode(env, *agent, seed, scene.episode.max_steps, observe);
      if (video) video->close();
      if (stats.interrupted) break;  // an unfinished episode is not a result
      EpisodeRow row{targets[t], repeat, seed, stats.length, stats.episode_return, stats.decisions_per_s(),
                     stats.env_steps_per_s(), stats.terminated, stats.truncated, stats.collisions, {}};
      for (int p = 0; p < kPhaseCount; ++p)
        for (int a = 0; a < kActionCount; ++a)
          row.action_counts[p][a] = static_cast<int>(actions.count(static_cast<EpisodePhase>(p), a));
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
  if (reused > 0)
    std::fprintf(stderr, "  resumed %s: kept %d finished episode%s of an earlier run\n", o.out.c_str(), reused,
                 reused == 1 ? "" : "s");
  result.interrupted = interrupted();
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_traces_csv(result.traces, out / "traces.csv");
  write_eval_summary(result, out / "summary.json");
  write_eval_plots(result, out);
  write_eval_report(result, out / "report.md");
  return result;
}

}  // namespace avt
