// The gain study behind agents/pbvs/pbvs_gains.cpp (see agents/pbvs/README.md). Disabled by
// default (minutes to an hour each, depending on the machine's load); run one with
//   build/bin/gain_search_test --gtest_also_run_disabled_tests --gtest_filter=*ForceOracle*
// Every study flies TRAINING targets only, from the paper's random initial states (no
// perturbations, up to 1000 steps), once per gain set of a small grid, and prints AEL / AER
// (reward r = r_vis - 1 * e), the episodes that lost the tracker and the mean e while it was on.
//  - *Oracle: the oracle (true p_C_T) on one training target, many starts: the control alone.
//    It does not depend on the model, since nothing but the camera looks at the mesh.
//  - *Kcf: PBVS-KCF, the real tracker, on all 12 training targets.
// The table is printed after every target, so an interrupted study still leaves numbers.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <memory>

#include "agents/oracle/oracle_agent.h"
#include "agents/pbvs/pbvs_agent.h"
#include "agents/pbvs/pbvs_gains.h"
#include "engine/io/target_library.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/library_scene.h"

namespace avt {
namespace {

// Sums over the episodes of one gain set.
struct Score {
  double length = 0;         // steps
  double ret = 0;            // reward units
  double tracked_steps = 0;  // steps before the tracker's first loss
  double tracked_error = 0;  // m, sum of e over those steps
  int lost = 0;              // episodes in which the tracker reported a loss
  int episodes = 0;

  void print(const PidGains& g) const {
    std::printf("  kp %5.1f ki %4.2f kd %5.0f %7.1f %8.1f %3d/%-3d %8.3f\n", g.kp, g.ki, g.kd, length / episodes,
                ret / episodes, lost, episodes, tracked_error / tracked_steps);
  }
};

// One episode of a fresh agent, added to `score`.
void fly(Environment& env, Agent& agent, std::uint64_t seed, Score& score) {
  bool lost = false;
  const int length = testing::run_agent(env, agent, seed, 1000, [&](const StepResult& r) {
    score.ret += r.reward;
    lost = lost || !agent.telemetry().tracker_ok;
    if (!lost) score.tracked_steps += 1, score.tracked_error += r.info.error_m;
    return true;
  });
  score.length += length;
  score.lost += lost;
  ++score.episodes;
}

using AgentFactory = std::function<std::unique_ptr<Agent>(const PidGains&)>;

// Flies every gain set from `seeds_per_target` starts on each of `targets`. Each (target, k)
// pair has its own seed, so the starts differ across targets too.
void search(ActuatorMode mode, const std::vector<PidGains>& grid, const std::vector<LibraryEntry>& targets,
            int seeds_per_target, const AgentFactory& make) {
  if (!testing::library_available()) GTEST_SKIP() << "assets/targets/manifest.json not generated yet";
  std::vector<Score> scores(grid.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    SceneSpec scene = testing::library_scene(targets[t].name, {0, 0, 5});
    scene.targets[0].initial.random = true;
    scene.chaser.actuator = mode;
    Environment env(scene);
    for (int k = 0; k < seeds_per_target; ++k)
      for (std::size_t g = 0; g < grid.size(); ++g) fly(env, *make(grid[g]), 1000 + 100 * t + k, scores[g]);
    std::printf("%s mode, %s, after %s:\n  %-28s %7s %8s %7s %8s\n", to_string(mode), make(grid[0])->name().c_str(),
                targets[t].name.c_str(), "gains", "AEL", "AER", "lost", "e on (m)");
    for (std::size_t g = 0; g < grid.size(); ++g) scores[g].print(grid[g]);
    std::fflush(stdout);
  }
}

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

std::vector<PidGains> force_grid() {
  std::vector<PidGains> grid;
  for (double kp : {15.0, 30.0, 45.0})
    for (double kd : {60.0, 120.0, 200.0}) grid.push_back(variant(ActuatorMode::Force, kp, 0, kd));
  return grid;
}

std::vector<PidGains> velocity_grid() {
  std::vector<PidGains> grid;
  for (double kp : {0.5, 1.0, 2.0})
    for (double ki : {0.0, 0.1, 0.3}) grid.push_back(variant(ActuatorMode::Velocity, kp, ki, 0));
  return grid;
}

std::vector<LibraryEntry> training() { return TargetLibrary::shipped().split("train"); }
std::vector<LibraryEntry> one_training_target() { return {*TargetLibrary::shipped().find("satellite_01")}; }

std::unique_ptr<Agent> oracle(const PidGains& g) { return std::make_unique<OracleAgent>(g); }
std::unique_ptr<Agent> pbvs_kcf(const PidGains& g) { return std::make_unique<PbvsAgent>(TrackerKind::Kcf, g); }

TEST(PbvsGainSearch, DISABLED_ForceOracle) {
  search(ActuatorMode::Force, force_grid(), one_training_target(), 24, oracle);
}
TEST(PbvsGainSearch, DISABLED_VelocityOracle) {
  search(ActuatorMode::Velocity, velocity_grid(), one_training_target(), 24, oracle);
}
TEST(PbvsGainSearch, DISABLED_ForceKcf) { search(ActuatorMode::Force, force_grid(), training(), 2, pbvs_kcf); }
TEST(PbvsGainSearch, DISABLED_VelocityKcf) {
  search(ActuatorMode::Velocity, velocity_grid(), training(), 2, pbvs_kcf);
}

}  // namespace
}  // namespace avt
