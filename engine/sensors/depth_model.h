#pragma once
// The depth sensor's read-out (scene sensors.depth): dropouts on dark surfaces, at grazing
// incidence and beyond the maximum range, then range noise sigma(z) = sigma0 + k z^2. A dropped
// pixel reads 0, which is also what the render writes where nothing is in range: one
// convention, "0 = no return".
#include "engine/image/image.h"
#include "engine/render/intrinsics.h"
#include "engine/scene/scene_spec.h"
#include "engine/sensors/sensor_state.h"

namespace avt {

// Reused from frame to frame (a StepScratch holds one).
struct DepthModelScratch {
  Image32f1 noise;  // N(0, 1) draws
};

// Incidence angle (rad) at pixel (x, y) of `depth_m`, between the pixel's ray and the surface
// normal from its neighbours' back-projected points (central differences, one-sided next to a
// pixel without a return). Negative when the neighbours give no normal (an isolated pixel).
double incidence_rad(const Intrinsics& intrinsics, const Image32f1& depth_m, int x, int y);

// Writes the sensor's depth (metres, 0 = no return) to `out`, sized like `depth_m`. `rgb` is
// the colour before the camera model (the surface's brightness decides a dark dropout);
// `k_per_m` is this episode's k (SensorState::depth_k_per_m). Draws from state.rng.
void apply_depth_model(const DepthSensorSpec& spec, SensorState& state, const Intrinsics& intrinsics,
                       const Image8u3& rgb, const Image32f1& depth_m, Image32f1& out, DepthModelScratch& scratch);

}  // namespace avt
