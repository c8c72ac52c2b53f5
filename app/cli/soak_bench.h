#pragma once
// `avt bench --soak N`: N short episodes in one process, alternating between the evaluation
// loop (one environment, one agent, episode after episode) and the studio's reset path (a
// SimSession reset, and every 100th one to an edited scene, which rebuilds its world). Prints resident
// memory and open file descriptors after a warm-up and at the end: a leak shows as growth.
namespace avt {

struct SoakOptions {
  int episodes = 10000;   // episodes in all, half through each path
  int steps = 5;          // control steps per episode
  int warmup = 100;       // episodes before the first reading (caches, shader compiles)
  bool json = false;      // print JSON instead of lines
};

int bench_soak(const SoakOptions& options);

}  // namespace avt
