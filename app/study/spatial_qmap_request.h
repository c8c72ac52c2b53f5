#pragma once
// What a spatial Q map sweeps (app/study/qmap_study.h), apart from the agent and the scene: a
// small value the studio's intents carry.
namespace avt {

// The plane a spatial map sweeps, in C: x-y at a depth z, or x-z at a height y.
enum class QmapPlane { XY, XZ };
const char* to_string(QmapPlane plane);  // "xy", "xz"

struct SpatialQmapRequest {
  QmapPlane plane = QmapPlane::XY;
  double level_m = 5;         // m, z of the x-y plane, or y of the x-z plane
  double half_width_m = 2.0;  // m, x spans +-half_width; y (x-y) or z - r*.z (x-z) too
  double grid_step_m = 0.5;   // m, between cells
};

}  // namespace avt
