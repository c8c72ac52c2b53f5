#include "agents/dqn/torch_runtime.h"

#include <malloc.h>
#include <torch/torch.h>

#include <cstdlib>
#include <string>

namespace avt {

namespace {

constexpr int kDefaultThreads = 1;
constexpr int kKeepBlocksBytes = 1 << 30;  // blocks below 1 GiB come from the heap and stay mapped
bool configured = false;

int default_threads() {
  if (const char* text = std::getenv("AVT_TORCH_THREADS")) {
    const int threads = std::atoi(text);
    if (threads >= 1 && threads <= 64) return threads;
  }
  return kDefaultThreads;
}

}  // namespace

void configure_torch_runtime(int threads) {
  if (!configured) {
    configured = true;
    mallopt(M_MMAP_THRESHOLD, kKeepBlocksBytes);
    mallopt(M_TRIM_THRESHOLD, kKeepBlocksBytes);
    // One inter-op thread: our networks run one operator at a time.
    try {
      torch::set_num_interop_threads(1);
    } catch (const c10::Error&) {
      // already fixed by an earlier torch call in this process; harmless
    }
  }
  torch::set_num_threads(threads > 0 ? threads : default_threads());
}

void ensure_torch_runtime() {
  if (!configured) configure_torch_runtime();
}

int torch_threads() { return torch::get_num_threads(); }

}  // namespace avt
