#include "app/studio/sim/step_pacer.h"

#include <algorithm>
#include <cmath>

namespace avt {

namespace {
constexpr double kMaxOwedSteps = 4;  // steps; beyond this a stall is forgotten
}

int StepPacer::due(double wall_dt_s) {
  owed_steps_ = std::min(owed_steps_ + wall_dt_s * factor_ / period_s_, kMaxOwedSteps);
  // A hair of slack, so that owed fractions summing to a whole step (0.75 + 0.25) pay it.
  const double steps = std::floor(owed_steps_ + 1e-9);
  owed_steps_ = std::max(0.0, owed_steps_ - steps);
  return static_cast<int>(steps);
}

double StepPacer::wait_s() const { return std::max(0.0, (1.0 - owed_steps_) * period_s_ / factor_); }

}  // namespace avt
