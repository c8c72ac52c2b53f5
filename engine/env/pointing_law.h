#pragma once
// The pointing law of a controlled chaser (docs/orbit.md, "Pointing"): the turn of the camera
// that brings a line of sight onto its optical axis z_C, the shortest way (no roll about the
// line of sight). PBVS feeds it its tracker's box centre, the oracles the true p_C_T.
#include <Eigen/Core>

#include "engine/render/intrinsics.h"

namespace avt {

// rad, rotation vector in C that turns z_C onto the direction of `line_of_sight_C` (any
// length > 0): axis z_C x d, angle acos(z_C . d). Zero for a point behind the camera's
// plane or at its centre: no turn from a meaningless direction.
Eigen::Vector3d turn_towards_C(const Eigen::Vector3d& line_of_sight_C);

// The same for the ray through pixel (u, v) px: ((u - cx) / fx, (v - cy) / fy, 1).
Eigen::Vector3d turn_towards_pixel_C(const Intrinsics& intrinsics, double u_px, double v_px);

// deg, the angle between the optical axis z_C and the line of sight to a point in C (the
// ground truth's pointing error); 0 for the origin itself.
double pointing_error_deg(const Eigen::Vector3d& p_C_m);

}  // namespace avt
