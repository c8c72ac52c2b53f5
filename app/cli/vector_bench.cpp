#include "app/cli/vector_bench.h"

#include "app/cli/bench_clock.h"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/env/action_set.h"
#include "engine/env/vector_env.h"

namespace avt {

namespace {

constexpr int kRounds = 3;  // interleaved rounds; the median is reported
const int kSizes[] = {1, 2, 4, 8, 16};

// Each rate is measured after `warmup` unmeasured steps (batches): a new world's first draws
// pay llvmpipe's shader compilation, which is not a per-step cost.
BenchRate single_rate(const SceneSpec& scene, int steps, int warmup) {
  Environment env(scene);
  env.reset(1);
  const ChaserCommand idle = command_from_action(0, scene.chaser);
  for (int i = 0; i < warmup; ++i) env.step(idle);
  const BenchClock start;
  for (int i = 0; i < steps; ++i) env.step(idle);
  return BenchRate(start, steps);
}

// Over all N environments.
BenchRate vector_rate(const SceneSpec& scene, int n, bool batch, int steps, int warmup) {
  VectorEnv vec(scene, n, batch);
  vec.reset(1);
  const std::vector<ChaserCommand> idle(static_cast<std::size_t>(n), command_from_action(0, scene.chaser));
  for (int i = 0; i < warmup; ++i) vec.step(idle);
  const int batches = std::max(10, steps / n);
  const BenchClock start;
  for (int i = 0; i < batches; ++i) vec.step(idle);
  return BenchRate(start, static_cast<double>(batches) * n);
}

}  // namespace

int bench_vector(const BenchOptions& o) {
  SceneSpec scene = bench_scene("satellite_03");  // the default scene's target
  const int px = o.resolution > 0 ? o.resolution : scene.camera.width_px;
  scene.camera.width_px = scene.camera.height_px = px;
  nlohmann::json rows = nlohmann::json::array();
  // Which GL did the work: a GPU's name, or llvmpipe (the CPU).
  const std::string renderer = CompiledWorld::compile(scene)->gl_renderer();
  if (!o.json) std::printf("GL renderer: %s; camera %dx%d\n", renderer.c_str(), px, px);
  if (!o.json)
    std::printf("%4s %16s %20s %20s %14s %14s %14s %14s %14s\n", "N", "single steps/s", "vector steps/s",
                "batched steps/s", "vector/single", "batched/single", "single CPU us", "vector CPU us", "batched CPU us");
  std::vector<int> sizes(std::begin(kSizes), std::end(kSizes));
  if (o.envs > 0) sizes = {o.envs};
  for (int n : sizes) {
    std::vector<double> single, per_env, batched, single_cpu, per_env_cpu, batched_cpu;
    // Interleaved, so a load change on the shared machine hits all three alike.
    for (int round = 0; round < kRounds; ++round) {
      const BenchRate one = single_rate(scene, o.steps, o.warmup);
      const BenchRate each = vector_rate(scene, n, false, o.steps, o.warmup);
      const BenchRate tiled = vector_rate(scene, n, true, o.steps, o.warmup);
      single.push_back(one.steps_per_s);
      per_env.push_back(each.steps_per_s);
      batched.push_back(tiled.steps_per_s);
      single_cpu.push_back(one.cpu_us_per_step);
      per_env_cpu.push_back(each.cpu_us_per_step);
      batched_cpu.push_back(tiled.cpu_us_per_step);
    }
    const double s = median(single), v = median(per_env), b = median(batched);
    const double sc = median(single_cpu), vc = median(per_env_cpu), bc = median(batched_cpu);
    rows.push_back({{"n", n}, {"single_steps_per_s", s}, {"vector_steps_per_s", v}, {"batched_steps_per_s", b},
                    {"vector_over_single", v / s}, {"batched_over_single", b / s}, {"single_cpu_us_per_step", sc},
                    {"vector_cpu_us_per_step", vc}, {"batched_cpu_us_per_step", bc}});
    if (!o.json)
      std::printf("%4d %16.0f %20.0f %20.0f %14.2f %14.2f %14.0f %14.0f %14.0f\n", n, s, v, b, v / s, b / s, sc, vc, bc);
    std::fflush(stdout);
  }
  if (o.json) std::printf("%s\n", nlohmann::json{{"vector", rows}, {"rounds", kRounds}, {"resolution_px", px},
                                                    {"gl_renderer", renderer}}.dump(2).c_str());
  return 0;
}

}  // namespace avt
