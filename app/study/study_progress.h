#pragma once
// Progress of a long study, for the CLI's progress line and the studio's background worker:
// called after each unit of work (a grid cell, a pattern episode) with the units done and the
// total. Returning false asks the study to stop; it then throws StudyCancelled.
#include <functional>
#include <stdexcept>

namespace avt {

using StudyProgress = std::function<bool(int done, int total)>;

struct StudyCancelled : std::runtime_error {
  StudyCancelled() : std::runtime_error("study cancelled") {}
};

// Reports one more unit; throws StudyCancelled when the caller asked to stop.
inline void report_progress(const StudyProgress& progress, int done, int total) {
  if (progress && !progress(done, total)) throw StudyCancelled();
}

}  // namespace avt
