// The gain study behind agents/pbvs/pbvs_gains.cpp (see agents/pbvs/README.md). Disabled by
// default (15-60 minutes per mode, depending on the machine's load); run it with
//   build/bin/gain_search_test --gtest_also_run_disabled_tests [--gtest_filter=*Force*]
// It flies PBVS-KCF (the real tracker) on the TRAINING targets only, from the paper's random
// initial states, for every gain set of a small grid, and prints AEL / AER (reward
// r = r_vis - 1 * e), how many episodes lost the tracker, and the mean e while it was on.
// The last row is the oracle (true p_C_T) with the fixed gains: the control alone, an upper bound.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <functional>

#include "agents/oracle/oracle_agent.h"
#include "agents/pbvs/pbvs_agent.h"
#include "agents/pbvs/pbvs_gains.h"
#include "engine/io/target_library.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/library_scene.h"

namespace avt {
namespace {

// Episodes per target. Each (target, k) pair has its own seed, so the initial states differ
// across targets too (one seed gives the same start whatever the model).
constexpr int kSeedsPerTarget = 2;

// Sums over the episodes of one agent configuration on the training targets.
struct Score {
  double length = 0;         // steps
  double ret = 0;            // reward units
  double tracked_steps = 0;  // steps before the tracker's first loss
  double tracked_error = 0;  // m, sum of e over those steps
  int lost = 0;              // episodes in which the tracker reported a loss
  int episodes = 0;

  void print(const char* label) const {
    std::printf("  %-28s %7.1f %8.1f %3d/%-3d %8.3f\n", label, length / episodes, ret / episodes, lost, episodes,
                tracked_error / tracked_steps);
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

void search(ActuatorMode mode, const std::vector<PidGains>& grid) {
  if (!testing::library_available()) GTEST_SKIP() << "assets/targets/manifest.json not generated yet";
  std::vector<Score> pbvs(grid.size());
  Score oracle;
  const std::vector<LibraryEntry> training = TargetLibrary::shipped().split("train");
  for (std::size_t t = 0; t < training.size(); ++t) {
    SceneSpec scene = testing::library_scene(training[t].name, {0, 0, 5});
    scene.targets[0].initial.random = true;
    scene.chaser.actuator = mode;
    Environment env(scene);
    for (int k = 0; k < kSeedsPerTarget; ++k) {
      const std::uint64_t seed = 1000 + 10 * t + k;
      for (std::size_t g = 0; g < grid.size(); ++g) {
        PbvsAgent pbvs_agent(TrackerKind::Kcf, grid[g]);
        fly(env, pbvs_agent, seed, pbvs[g]);
      }
      OracleAgent oracle_agent;
      fly(env, oracle_agent, seed, oracle);
    }
    // The table so far after every target, so an interrupted study still leaves numbers.
    std::printf("%s mode, after %s: %d training episodes per row\n", to_string(mode), training[t].name.c_str(),
                oracle.episodes);
    std::printf("  %-28s %7s %8s %7s %8s\n", "agent", "AEL", "AER", "lost", "e on (m)");
    for (std::size_t g = 0; g < grid.size(); ++g) {
      char label[64];
      std::snprintf(label, sizeof label, "pbvs-kcf kp %.1f ki %.2f kd %.0f", grid[g].kp, grid[g].ki, grid[g].kd);
      pbvs[g].print(label);
    }
    oracle.print("oracle, fixed gains");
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

TEST(PbvsGainSearch, DISABLED_ForceMode) {
  std::vector<PidGains> grid;
  for (double kp : {15.0, 30.0, 45.0})
    for (double kd : {60.0, 120.0, 200.0}) grid.push_back(variant(ActuatorMode::Force, kp, 0, kd));
  search(ActuatorMode::Force, grid);
}

TEST(PbvsGainSearch, DISABLED_VelocityMode) {
  std::vector<PidGains> grid;
  for (double kp : {0.5, 1.0, 2.0})
    for (double ki : {0.0, 0.1, 0.3}) grid.push_back(variant(ActuatorMode::Velocity, kp, ki, 0));
  search(ActuatorMode::Velocity, grid);
}

}  // namespace
}  // namespace avt
