#pragma once
// The camera images of an episode's current moment, held in its EpisodeState so that a
// restored state observes without rendering again. Copies are deep: a snapshot owns its frame.
#include "engine/render/camera_images.h"

namespace avt {

struct CameraFrame {
  CameraImages raw;           // this moment's render, before blur (mask included)
  Image8u3 blurred_rgb;       // H x W, the observation's colour when blur is on
  Image32f1 blurred_depth_m;  // m, H x W, the observation's depth when blur is on
  Image8u3 sensed_rgb;        // H x W, the camera model's read-out when sensors.camera is on
  Image32f1 sensed_depth_m;   // m, H x W, the depth model's read-out (0 = no return) when sensors.depth is on

  CameraFrame() = default;
  CameraFrame(const CameraFrame& other);
  CameraFrame& operator=(const CameraFrame& other);
  CameraFrame(CameraFrame&&) = default;
  CameraFrame& operator=(CameraFrame&&) = default;
};

}  // namespace avt
