#include "app/studio/sim/thread_priority.h"

#include <sys/resource.h>
#include <unistd.h>

namespace avt {

namespace {
constexpr int kNiceIncrement = 10;  // nice units; CFS then weighs the UI about 10:1
}

void lower_thread_priority() {
  // PRIO_PROCESS with a thread id addresses that thread alone on Linux. Failure (a sandbox
  // that forbids it) only costs UI smoothness, so it is ignored.
  const id_t tid = static_cast<id_t>(gettid());
  const int current = getpriority(PRIO_PROCESS, tid);
  [[maybe_unused]] const int ignored = setpriority(PRIO_PROCESS, tid, current + kNiceIncrement);
}

}  // namespace avt
