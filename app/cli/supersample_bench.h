#pragma once
// `avt bench --supersample`: what the DQN reads, made three ways, side by side in one run. The
// reference renders 256 x 256 and area-averages each frame to --resolution (the frame
// encoder's cv::resize(INTER_AREA)); the others render the camera at --resolution directly,
// with camera.supersample 1, 2 and 4. For each: steps/s and process CPU per step (the resize
// included where it is needed), and the mean absolute difference of colour (levels) and depth
// (m) to the reference over the same trajectory (the physics is the same in all four).
#include "app/cli/bench_command.h"

namespace avt {

int bench_supersample(const BenchOptions& options);

}  // namespace avt
