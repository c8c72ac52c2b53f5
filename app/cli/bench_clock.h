#pragma once
// Wall and process CPU time for the benches: the CPU time counts every thread of the process
// (llvmpipe's rasterizers and OpenCV's pool too), so it stays a fair figure on a shared
// machine where wall time swings with the load.
#include <chrono>
#include <ctime>

namespace avt {

struct BenchClock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  double cpu_s = process_cpu_s();
  static double process_cpu_s() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
};

// Environment steps per second, and CPU microseconds spent per environment step, since `start`.
struct BenchRate {
  double steps_per_s = 0;
  double cpu_us_per_step = 0;
  BenchRate(const BenchClock& start, double steps)
      : steps_per_s(steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - start.wall).count()),
        cpu_us_per_step(1e6 * (BenchClock::process_cpu_s() - start.cpu_s) / steps) {}
};

}  // namespace avt
