#include "app/study/gain_study.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <vector>

#include "agents/oracle/oracle_agent.h"
#include "agents/pbvs/pbvs_agent.h"
#include "agents/pbvs/pbvs_gains.h"
#include "app/common/episode_runner.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "engine/env/environment.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"

namespace avt {

namespace {

constexpr int kMaxSteps = 1000;    // steps, the paper's episode limit
constexpr int kQuickSteps = 60;    // steps of a --quick episode

// Sums over the episodes of one gain set.
struct Score {
  double length = 0;         // steps
  double ret = 0;            // reward units
  double tracked_steps = 0;  // steps before the tracker's first loss
  double tracked_error = 0;  // m, sum of e over those steps
  int lost = 0;              // episodes in which the tracker reported a loss
  int episodes = 0;
};

// The fixed gains of `mode` with kp, ki, kd replaced.
PidGains variant(ActuatorMode mode, double kp, double ki, double kd) {
  ChaserSpec chaser;
  chaser.actuator = mode;
  PidGains g = pbvs_gains(chaser);
  g.kp = kp;
  g.ki = ki;
  g.kd = kd;
  return g;
}

// Force: kp x kd; velocity: kp x ki (the velocity loop has no derivative term).
std::vector<PidGains> gain_grid(ActuatorMode mode, bool quick) {
  std::vector<PidGains> grid;
  if (mode == ActuatorMode::Force) {
    for (double kp : {15.0, 30.0, 45.0})
      for (double kd : {60.0, 120.0, 200.0}) grid.push_back(variant(mode, kp, 0, kd));
  } else {
    for (double kp : {0.5, 1.0, 2.0})
      for (double ki : {0.0, 0.1, 0.3}) grid.push_back(variant(mode, kp, ki, 0));
  }
  if (quick) grid.resize(2);
  return grid;
}

std::unique_ptr<Agent> make_study_agent(const std::string& agent, const PidGains& g) {
  if (agent == "oracle") return std::make_unique<OracleAgent>(g);
  return std::make_unique<PbvsAgent>(TrackerKind::Kcf, g);
}

// One episode of a fresh agent, added to `score`.
void fly(Environment& env, Agent& agent, std::uint64_t seed, int max_steps, Score& score) {
  bool lost = false;
  const EpisodeStats stats = run_headless_episode(env, agent, seed, max_steps, [&](const StepResult& r, const ChaserCommand* c) {
    if (!c) return;
    lost = lost || !agent.telemetry().tracker_ok;
    if (!lost) score.tracked_steps += 1, score.tracked_error += r.info.error_m;
  });
  score.length += stats.length;
  score.ret += stats.episode_return;
  score.lost += lost;
  ++score.episodes;
}

std::string gains_csv(const std::vector<PidGains>& grid, const std::vector<Score>& scores) {
  std::ostringstream csv;
  csv << "kp,ki,kd,episodes,ael,aer,lost,mean_error_tracked_m\n";
  for (std::size_t g = 0; g < grid.size(); ++g) {
    const Score& s = scores[g];
    char row[160];
    std::snprintf(row, sizeof row, "%g,%g,%g,%d,%.2f,%.2f,%d,%.3f\n", grid[g].kp, grid[g].ki, grid[g].kd, s.episodes,
                  s.length / s.episodes, s.ret / s.episodes, s.lost, s.tracked_error / std::max(1.0, s.tracked_steps));
    csv << row;
  }
  return csv.str();
}

void check_options(const GainStudyOptions& o) {
  if (o.agent != "oracle" && o.agent != "pbvs:kcf")
    throw InputError("command line", "--agent", "must be oracle or pbvs:kcf (got \"" + o.agent + "\")");
  if (o.actuator != "force" && o.actuator != "velocity")
    throw InputError("command line", "--actuator", "must be force or velocity (got \"" + o.actuator + "\")");
  if (o.seeds_per_target < 0) throw InputError("command line", "--seeds", "must be at least 0");
}

}  // namespace

void run_gain_study(const GainStudyOptions& o) {
  check_options(o);
  const ActuatorMode mode = o.actuator == "force" ? ActuatorMode::Force : ActuatorMode::Velocity;
  const bool oracle = o.agent == "oracle";
  const std::vector<PidGains> grid = gain_grid(mode, o.quick);
  const TargetLibrary& library = TargetLibrary::shipped();
  std::vector<LibraryEntry> targets = oracle ? std::vector<LibraryEntry>{*library.find("satellite_01")} : library.split("train");
  if (o.quick) targets.resize(1);
  const int seeds = o.quick ? 1 : o.seeds_per_target > 0 ? o.seeds_per_target : (oracle ? 24 : 2);
  const int max_steps = o.quick ? kQuickSteps : kMaxSteps;
  std::filesystem::create_directories(o.out);
  install_interrupt_handler();

  std::vector<Score> scores(grid.size());
  ProgressLine progress("gain study " + o.agent + " " + o.actuator, static_cast<long>(targets.size() * seeds * grid.size()), "episodes");
  long done = 0;
  for (std::size_t t = 0; t < targets.size() && !interrupted(); ++t) {
    SceneSpec scene;
    scene.name = "gain_study_" + targets[t].name;
    scene.chaser.actuator = mode;
    scene.targets.emplace_back();
    scene.targets[0].model = targets[t].name;
    Environment env(scene);
    // Each (target, start) pair has its own seed, so the starts differ across targets too.
    for (int k = 0; k < seeds && !interrupted(); ++k)
      for (std::size_t g = 0; g < grid.size() && !interrupted(); ++g) {
        fly(env, *make_study_agent(o.agent, grid[g]), 1000 + 100 * t + static_cast<std::uint64_t>(k), max_steps, scores[g]);
        progress.update(++done);
      }
    write_file_atomically(std::filesystem::path(o.out) / "gains.csv", gains_csv(grid, scores));
  }
  progress.finish();
  std::printf("%s", gains_csv(grid, scores).c_str());
}

}  // namespace avt
