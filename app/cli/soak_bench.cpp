#include "app/cli/soak_bench.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>

#include "agents/registry.h"
#include "app/cli/bench_command.h"
#include "app/common/episode_runner.h"
#include "app/common/interrupt.h"
#include "app/common/progress_line.h"
#include "app/studio/sim/sim_session.h"

namespace avt {

namespace {

constexpr const char* kAgent = "pbvs:csrt";  // the agent with the most per-episode state (a tracker)
constexpr const char* kModel = "satellite_03";

struct Reading {
  double rss_mb = 0;  // MB, resident set (/proc/self/statm)
  int open_fds = 0;   // entries of /proc/self/fd
};

Reading read_process() {
  Reading r;
  std::ifstream statm("/proc/self/statm");
  double size = 0, resident = 0;
  statm >> size >> resident;
  r.rss_mb = resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator("/proc/self/fd")) ++r.open_fds;
  return r;
}

constexpr int kRebuildEvery = 100;  // studio episodes between resets to an edited scene

// The studio's path: a reset (Backspace), and every kRebuildEvery-th one to an edited scene,
// which rebuilds the world as an edit does; then the session steps as its thread would.
void studio_episode(SimSession& session, const SceneSpec& scene, std::uint64_t seed, int steps, bool rebuild) {
  std::optional<SceneSpec> edited;
  if (rebuild) {
    edited = scene;
    edited->seed = seed;
  }
  session.apply(sim::Reset{edited, seed});
  for (int s = 0; s < steps; ++s) session.step();
}

}  // namespace

int bench_soak(const SoakOptions& o) {
  install_interrupt_handler();
  SceneSpec scene = bench_scene(kModel);
  scene.episode.max_steps = o.steps;
  std::unique_ptr<Agent> agent = make_agent(kAgent);
  Reading start, end;
  ProgressLine progress("soak", o.episodes, "episodes");
  int done = 0;
  {
    Environment env(scene);
    SimSession session(scene, kAgent, 1);
    for (; done < o.episodes && !interrupted(); ++done) {
      if (done == std::min(o.warmup, o.episodes - 1)) start = read_process();
      const auto seed = static_cast<std::uint64_t>(done + 1);
      if (done % 2 == 0) run_headless_episode(env, *agent, seed, o.steps);
      else studio_episode(session, scene, seed, o.steps, (done / 2) % kRebuildEvery == 0);
      progress.update(done + 1);
    }
    end = read_process();
  }
  progress.finish();
  const double growth_pct = start.rss_mb > 0 ? 100.0 * (end.rss_mb - start.rss_mb) / start.rss_mb : 0;
  if (o.json) {
    std::printf("%s\n", nlohmann::json{{"episodes", done}, {"steps_per_episode", o.steps}, {"warmup", o.warmup},
                                       {"rss_mb_start", start.rss_mb}, {"rss_mb_end", end.rss_mb},
                                       {"rss_growth_pct", growth_pct}, {"open_fds_start", start.open_fds},
                                       {"open_fds_end", end.open_fds}}
                            .dump(2)
                            .c_str());
  } else {
    std::printf("soak: %d episodes of %d steps (%s, %s), half through the evaluation loop, half through "
                "the studio's reset path (a world rebuild every %d)\n", done, o.steps, kModel, kAgent, kRebuildEvery);
    std::printf("  after %d warm-up episodes: RSS %.1f MB, %d open file descriptors\n", o.warmup, start.rss_mb,
                start.open_fds);
    std::printf("  at the end:               RSS %.1f MB, %d open file descriptors\n", end.rss_mb, end.open_fds);
    std::printf("  RSS growth %+.2f %% (goal < 5 %%), descriptor growth %+d (goal 0)\n", growth_pct,
                end.open_fds - start.open_fds);
  }
  return interrupted() ? kExitInterrupted : 0;
}

}  // namespace avt
