#include "app/studio/study/study_results.h"

#include <cstdio>

namespace avt {

void StudyResults::take(StudyOutcome outcome, std::string& message, bool& error) {
  error = !outcome.error.empty();
  if (error) {
    message = outcome.error;
    return;
  }
  if (outcome.cancelled) {
    message = "study cancelled";
    return;
  }
  char text[160];
  if (outcome.qmap) {
    qmap = std::move(outcome.qmap);
    ++qmap_version;
    std::snprintf(text, sizeof text, "spatial Q map of %s: %d x %d cells, Q in [%.2f, %.2f]", qmap->target.c_str(),
                  qmap->columns, qmap->rows, qmap->q_min, qmap->q_max);
  }
  if (outcome.motion) {
    motion = std::move(outcome.motion);
    motion_options = outcome.motion_options;
    std::snprintf(text, sizeof text, "motion study of %s: agreement %.3f (chance %.3f) over %zu episodes",
                  motion->agent_name.c_str(), motion->agreement, motion->chance, motion->cells.size());
  }
  message = text;
}

}  // namespace avt
