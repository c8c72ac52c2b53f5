#pragma once
// `avt bench`: environment steps per second for each library target with RGB-D rendering at
// 256x256 (physics, render and read-back together, simulation on one thread).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "engine/scene/scene_spec.h"

namespace avt {

struct BenchOptions {
  int steps = 400;     // measured steps per target
  int warmup = 20;     // unmeasured steps first (JIT shaders, caches)
  bool json = false;   // print JSON instead of a table
  std::string agents;  // comma list of agent specs: measure their decisions/s instead
  bool dqn = false;    // measure each Q-network's cost and decisions/s instead
  bool vector = false; // measure VectorEnv's aggregate steps/s for N = 1..16 instead
  int resolution = 0;  // px, > 0: the vector bench's camera (else 256) or the network's (else 64)
  bool supersample = false;  // compare 256 px + resize with native renders at --resolution instead
  int envs = 0;        // > 0: the vector bench measures this N only (else 1, 2, 4, 8, 16)
  int soak = 0;        // > 0: run this many short episodes and report memory and descriptors
  int soak_steps = 5;  // steps per soak episode
  std::string perturb = "none";  // --perturb list: when not none, each target is measured with and without it
  std::string lighting = "none";  // "full": also measure each target under the `lighting` block, side by side
};

// The paper's default scene with library model `model` held at r*, slowly spinning, so every
// measured frame renders the whole model.
SceneSpec bench_scene(const std::string& model);
// The same under a full `lighting` block: sun shadows (targets and the chaser's box), specular
// highlights and the Earth's albedo light.
SceneSpec lit_bench_scene(const std::string& model);

// The median of a bench's repeated figures (the mean of the middle two for an even count; 0
// for none): these machines are shared and noisy, so benches quote medians.
double median(std::vector<double> values);

void add_bench_command(CLI::App& app, BenchOptions& options);
int bench_command(const BenchOptions& options);

}  // namespace avt
