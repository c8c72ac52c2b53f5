// The gain study behind agents/pbvs/pbvs_gains.cpp (see agents/pbvs/README.md). Disabled by
// default (several minutes); run it with
//   build/bin/gain_search_test --gtest_also_run_disabled_tests
// It flies PBVS-KCF (the real tracker) on TRAINING targets only, from the paper's random initial
// states, for every gain set of a small grid, and prints AEL / AER (reward r = r_vis - 1 * e).
#include <gtest/gtest.h>

#include <cstdio>

#include "agents/pbvs/pbvs_agent.h"
#include "agents/pbvs/pbvs_gains.h"
#include "engine/io/target_library.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/library_scene.h"

namespace avt {
namespace {

constexpr int kSeedsPerTarget = 2;

// Mean episode length and return of one gain set over the training targets.
struct Score {
  double length = 0;  // steps
  double ret = 0;     // reward units
  int episodes = 0;
};

void search(ActuatorMode mode, const std::vector<PidGains>& grid) {
  if (!testing::library_available()) GTEST_SKIP() << "assets/targets/manifest.json not generated yet";
  std::vector<Score> scores(grid.size());
  for (const LibraryEntry& entry : TargetLibrary::shipped().split("train")) {
    SceneSpec scene = testing::library_scene(entry.name, {0, 0, 5});
    scene.targets[0].initial.random = true;
    scene.chaser.actuator = mode;
    Environment env(scene);
    for (std::size_t g = 0; g < grid.size(); ++g)
      for (int seed = 0; seed < kSeedsPerTarget; ++seed) {
        PbvsAgent agent(TrackerKind::Kcf, grid[g]);
        double ret = 0;
        const int length = testing::run_agent(env, agent, 1000 + seed, 1000, [&](const StepResult& r) {
          ret += r.reward;
          return true;
        });
        scores[g].length += length;
        scores[g].ret += ret;
        ++scores[g].episodes;
      }
    std::printf("  done %s\n", entry.name.c_str());
    std::fflush(stdout);
  }
  std::printf("%s mode, PBVS-KCF, %d training episodes per gain set\n", to_string(mode), scores[0].episodes);
  std::printf("  %6s %6s %6s %8s %9s\n", "kp", "ki", "kd", "AEL", "AER");
  for (std::size_t g = 0; g < grid.size(); ++g)
    std::printf("  %6.2f %6.2f %6.1f %8.1f %9.1f\n", grid[g].kp, grid[g].ki, grid[g].kd,
                scores[g].length / scores[g].episodes, scores[g].ret / scores[g].episodes);
}

TEST(PbvsGainSearch, DISABLED_ForceMode) {
  std::vector<PidGains> grid;
  for (double kp : {15.0, 30.0, 45.0})
    for (double kd : {60.0, 120.0, 200.0}) {
      PidGains g = pbvs_gains(ChaserSpec{});
      g.kp = kp;
      g.kd = kd;
      grid.push_back(g);
    }
  search(ActuatorMode::Force, grid);
}

TEST(PbvsGainSearch, DISABLED_VelocityMode) {
  ChaserSpec velocity;
  velocity.actuator = ActuatorMode::Velocity;
  std::vector<PidGains> grid;
  for (double kp : {0.5, 1.0, 2.0})
    for (double ki : {0.0, 0.1, 0.3}) {
      PidGains g = pbvs_gains(velocity);
      g.kp = kp;
      g.ki = ki;
      grid.push_back(g);
    }
  search(ActuatorMode::Velocity, grid);
}

}  // namespace
}  // namespace avt
