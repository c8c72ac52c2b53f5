#pragma once
// A supersampled camera's images averaged down by an integer factor per axis: colour and
// metric depth by cv::resize(INTER_AREA) (each pixel the mean of its factor x factor block,
// sky depth 0 included, exactly as the DQN's frame encoder resizes a larger render), the id
// mask by each block's centre sample (ids are labels, not values to average).
#include "engine/render/camera_images.h"

namespace avt {

// `out` takes fine's size divided by `factor` (which must divide it), reusing its buffers.
void average_down(const CameraImages& fine, int factor, CameraImages& out);

}  // namespace avt
