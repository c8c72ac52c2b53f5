#pragma once
// What one camera render reads back: colour, metric depth and object ids. No GL here, so
// any layer may hold images.
#include "engine/image/image.h"

namespace avt {

struct CameraImages {
  Image8u3 rgb;      // H x W, RGB order
  Image32f1 depth_m; // H x W, metres along the optical axis, 0 where nothing is in range
  Image8u1 mask;     // H x W, object id per pixel (0 = background)
};

}  // namespace avt
