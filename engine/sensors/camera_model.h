#pragma once
// The camera's read-out (scene sensors.camera): exposure, shot and read noise, full well and
// blooming, then 8-bit quantisation. It runs on the rendered (and blurred) colour, since the
// blur stands for the exposure's integration and the noise comes at read-out.
#include <vector>

#include "engine/image/image.h"
#include "engine/scene/scene_spec.h"
#include "engine/sensors/sensor_state.h"

namespace avt {

// Float buffers reused from frame to frame (a StepScratch holds one): no allocation per step.
struct CameraModelScratch {
  Image32f3 signal_levels;    // levels, the exposed signal
  Image32f3 noise;            // N(0, 1) draws
  Image32f3 excess_levels;    // levels, charge above saturation that spills each way
  std::vector<float> carry;   // levels per column and channel, charge on its way along the column
};

// Auto-exposure's gain after a frame of mean rendered level `mean_level` seen for `dt_s`:
// first order towards target_level / mean_level, within [min_gain, max_gain]. A black
// frame (mean 0) leaves the gain unchanged.
double next_auto_gain(const CameraSensorSpec& spec, double gain, double mean_level, double dt_s);

// Writes the camera's 8-bit read-out of `rendered` to `out` (sized like it). `dt_s` is the
// time since the last frame (0 at a first frame: auto-exposure keeps its gain).
// Order: gain (auto: updated from this frame first), shot and read noise from the sensor
// stream, clipping at saturation_level with bloom_fraction of the excess spilt along the
// column (half up, half down, each pixel filled to saturation before the charge moves on; what
// leaves the image is lost), then rounding to [0, 255].
void apply_camera_model(const CameraSensorSpec& spec, SensorState& state, double dt_s, const Image8u3& rendered,
                        Image8u3& out, CameraModelScratch& scratch);

}  // namespace avt
