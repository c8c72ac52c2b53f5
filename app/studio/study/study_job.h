#pragma once
// What the Study panel asks the background worker to compute, and what comes back. Jobs are
// values: the scene and agent spec as they run at the moment of the click, so the worker
// builds its own environment and agent and never touches the simulation's.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "app/study/motion_study.h"
#include "app/study/qmap_study.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// A spatial Q map of the current moment (app/study/qmap_study.h, compute_spatial_qmap).
struct SpatialSweepJob {
  SceneSpec scene;                  // the running scene; target 0 is swept
  std::string agent_spec;           // the running agent (it must report Q-values)
  SpatialQmapRequest request;       // plane, level, extent, spacing
  Eigen::Quaterniond q_C_T = Eigen::Quaterniond::Identity();  // the target's attitude at the moment
  std::uint64_t seed = 0;           // the running episode's
};

// The motion-pattern study (app/study/motion_study.h, compute_motion_study).
struct MotionStudyJob {
  SceneSpec base;                   // the running scene: chaser, camera, episode rules
  MotionStudyOptions options;       // agent, patterns, targets ("scene" or "eval"), steps
};

using StudyJob = std::variant<SpatialSweepJob, MotionStudyJob>;

// A finished job: its result, or why there is none.
struct StudyOutcome {
  std::optional<SpatialQmap> qmap;
  std::optional<MotionStudyResult> motion;
  MotionStudyOptions motion_options;  // what the motion study ran with (its summary.json says so)
  std::string error;                  // "error: ..." (refused input) or "runtime error: ..."
  bool cancelled = false;
};

}  // namespace avt
