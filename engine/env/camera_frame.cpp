#include "engine/env/camera_frame.h"

namespace avt {

CameraFrame::CameraFrame(const CameraFrame& other)
    : raw{other.raw.rgb.clone(), other.raw.depth_m.clone(), other.raw.mask.clone()},
      blurred_rgb(other.blurred_rgb.clone()),
      blurred_depth_m(other.blurred_depth_m.clone()),
      sensed_rgb(other.sensed_rgb.clone()),
      sensed_depth_m(other.sensed_depth_m.clone()) {}

CameraFrame& CameraFrame::operator=(const CameraFrame& other) {
  if (this != &other) *this = CameraFrame(other);
  return *this;
}

}  // namespace avt
