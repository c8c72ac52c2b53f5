#include "app/cli/vector_bench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "engine/env/action_set.h"
#include "engine/env/vector_env.h"

namespace avt {

namespace {

constexpr int kRounds = 3;  // interleaved rounds; the median is reported
const int kSizes[] = {1, 2, 4, 8, 16};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Each rate is measured after `warmup` unmeasured steps (batches): a new world's first draws
// pay llvmpipe's shader compilation, which is not a per-step cost.
double single_rate(const SceneSpec& scene, int steps, int warmup) {
  Environment env(scene);
  env.reset(1);
  const ChaserCommand idle = command_from_action(0, scene.chaser);
  for (int i = 0; i < warmup; ++i) env.step(idle);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) env.step(idle);
  return steps / seconds_since(start);
}

// Environment steps per second over all N environments.
double vector_rate(const SceneSpec& scene, int n, bool batch, int steps, int warmup) {
  VectorEnv vec(scene, n, batch);
  vec.reset(1);
  const std::vector<ChaserCommand> idle(static_cast<std::size_t>(n), command_from_action(0, scene.chaser));
  for (int i = 0; i < warmup; ++i) vec.step(idle);
  const int batches = std::max(10, steps / n);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < batches; ++i) vec.step(idle);
  return static_cast<double>(batches) * n / seconds_since(start);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int bench_vector(const BenchOptions& o) {
  const SceneSpec scene = bench_scene("satellite_03");  // the default scene's target
  nlohmann::json rows = nlohmann::json::array();
  if (!o.json)
    std::printf("%4s %16s %20s %20s %14s\n", "N", "single steps/s", "vector steps/s", "batched steps/s",
                "batched/single");
  for (int n : kSizes) {
    std::vector<double> single, per_env, batched;
    // Interleaved, so a load change on the shared machine hits all three alike.
    for (int round = 0; round < kRounds; ++round) {
      single.push_back(single_rate(scene, o.steps, o.warmup));
      per_env.push_back(vector_rate(scene, n, false, o.steps, o.warmup));
      batched.push_back(vector_rate(scene, n, true, o.steps, o.warmup));
    }
    const double s = median(single), v = median(per_env), b = median(batched);
    rows.push_back({{"n", n}, {"single_steps_per_s", s}, {"vector_steps_per_s", v}, {"batched_steps_per_s", b},
                    {"batched_over_single", b / s}});
    if (!o.json) std::printf("%4d %16.0f %20.0f %20.0f %14.2f\n", n, s, v, b, b / s);
    std::fflush(stdout);
  }
  if (o.json) std::printf("%s\n", nlohmann::json{{"vector", rows}, {"rounds", kRounds}}.dump(2).c_str());
  return 0;
}

}  // namespace avt
