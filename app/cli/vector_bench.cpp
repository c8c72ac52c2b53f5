#include "app/cli/vector_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <nlohmann/json.hpp>

#include "engine/env/action_set.h"
#include "engine/env/vector_env.h"

namespace avt {

namespace {

constexpr int kRounds = 3;  // interleaved rounds; the median is reported
const int kSizes[] = {1, 2, 4, 8, 16};

// Wall and process CPU time (every thread: llvmpipe's rasterizers and OpenCV's pool too).
struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu_s = process_cpu_s();
  static double process_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

// Environment steps per second, and CPU microseconds spent per environment step.
struct Rate {
  double steps_per_s = 0;
  double cpu_us_per_step = 0;
  Rate(const Clock& start, double steps)
      : steps_per_s(steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - start.wall).count()),
        cpu_us_per_step(1e6 * (Clock::process_cpu_s() - start.cpu_s) / steps) {}
};

// Each rate is measured after `warmup` unmeasured steps (batches): a new world's first draws
// pay llvmpipe's shader compilation, which is not a per-step cost.
Rate single_rate(const SceneSpec& scene, int steps, int warmup) {
  Environment env(scene);
  env.reset(1);
  const ChaserCommand idle = command_from_action(0, scene.chaser);
  for (int i = 0; i < warmup; ++i) env.step(idle);
  const Clock start;
  for (int i = 0; i < steps; ++i) env.step(idle);
  return Rate(start, steps);
}

// Over all N environments.
Rate vector_rate(const SceneSpec& scene, int n, bool batch, int steps, int warmup) {
  VectorEnv vec(scene, n, batch);
  vec.reset(1);
  const std::vector<ChaserCommand> idle(static_cast<std::size_t>(n), command_from_action(0, scene.chaser));
  for (int i = 0; i < warmup; ++i) vec.step(idle);
  const int batches = std::max(10, steps / n);
  const Clock start;
  for (int i = 0; i < batches; ++i) vec.step(idle);
  return Rate(start, static_cast<double>(batches) * n);
}

}  // namespace

int bench_vector(const BenchOptions& o) {
  const SceneSpec scene = bench_scene("satellite_03");  // the default scene's target
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json)
    std::printf("%4s %16s %20s %20s %14s %14s %14s\n", "N", "single steps/s", "vector steps/s", "batched steps/s",
                "batched/single", "single CPU us", "batched CPU us");
  for (int n : kSizes) {
    std::vector<double> single, per_env, batched, single_cpu, batched_cpu;
    // Interleaved, so a load change on the shared machine hits all three alike.
    for (int round = 0; round < kRounds; ++round) {
      const Rate one = single_rate(scene, o.steps, o.warmup);
      const Rate each = vector_rate(scene, n, false, o.steps, o.warmup);
      const Rate tiled = vector_rate(scene, n, true, o.steps, o.warmup);
      single.push_back(one.steps_per_s);
      per_env.push_back(each.steps_per_s);
      batched.push_back(tiled.steps_per_s);
      single_cpu.push_back(one.cpu_us_per_step);
      batched_cpu.push_back(tiled.cpu_us_per_step);
    }
    const double s = median(single), v = median(per_env), b = median(batched);
    const double sc = median(single_cpu), bc = median(batched_cpu);
    rows.push_back({{"n", n}, {"single_steps_per_s", s}, {"vector_steps_per_s", v}, {"batched_steps_per_s", b},
                    {"batched_over_single", b / s}, {"single_cpu_us_per_step", sc}, {"batched_cpu_us_per_step", bc}});
    if (!o.json) std::printf("%4d %16.0f %20.0f %20.0f %14.2f %14.0f %14.0f\n", n, s, v, b, b / s, sc, bc);
    std::fflush(stdout);
  }
  if (o.json) std::printf("%s\n", nlohmann::json{{"vector", rows}, {"rounds", kRounds}}.dump(2).c_str());
  return 0;
}

}  // namespace avt
