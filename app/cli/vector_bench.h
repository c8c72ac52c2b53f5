#pragma once
// `avt bench --vector`: aggregate environment steps/s of VectorEnv (N environments on one
// compiled world) for N = 1, 2, 4, 8, 16, with the batch renderer and with one render per
// environment, against a single Environment measured in the same run (ratios, not absolutes,
// are what compare on a shared machine). It also gives the process CPU time per environment
// step (all threads), which bounds what any batching can reach on a given number of cores.
#include "app/cli/bench_command.h"

namespace avt {

int bench_vector(const BenchOptions& options);

}  // namespace avt
