#pragma once
// The latest outcome of each kind of study job, as the Study panel shows and dumps them.
#include <cstdint>
#include <optional>
#include <string>

#include "app/studio/study/study_job.h"
#include "app/studio/study/study_worker.h"

namespace avt {

struct StudyResults {
  StudyProgressView progress;              // the job in progress, if any
  std::optional<SpatialQmap> qmap;         // the last spatial map
  std::optional<MotionStudyResult> motion; // the last motion study
  MotionStudyOptions motion_options;       // and what it ran with
  std::uint64_t qmap_version = 0;          // increments with each new map (textures follow it)

  // Takes a finished job's result; its message (done, cancelled or the error) in `message`.
  void take(StudyOutcome outcome, std::string& message, bool& error);
};

}  // namespace avt
