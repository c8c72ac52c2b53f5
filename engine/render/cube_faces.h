#pragma once
// An equirectangular map (column 0 at longitude -180 deg, row 0 at latitude +90 deg, in a frame
// with z north and x at longitude 0) resampled onto the six faces of a GL cube map, so that a
// shader samples it by direction: no trigonometry per pixel, and no seam at the date line.
#include <Eigen/Core>
#include <array>

#include "engine/image/image.h"

namespace avt {

// Faces in GL's order (+x, -x, +y, -y, +z, -z), each face_px square, row 0 at t = 0 as
// glTexImage2D takes them; bilinear, wrapping in longitude.
std::array<Image8u3, 6> cube_faces_from_equirect(const Image8u3& map, int face_px);

// The direction (unnormalised) GL samples at face `face`, texel centre (s, t) in [0, 1].
Eigen::Vector3d cube_face_direction(int face, double s, double t);

}  // namespace avt
