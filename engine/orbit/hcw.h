#pragma once
// Hill-Clohessy-Wiltshire relative motion about a circular reference orbit of mean motion n,
// in its LVLH frame L (x radial, y along-track, z normal): linearised, so good while the
// separation is small beside the orbit radius.
//   x'' = 3 n^2 x + 2 n y',   y'' = -2 n x',   z'' = -n^2 z
#include <Eigen/Core>

#include "engine/orbit/lvlh.h"

namespace avt {

// m/s^2 in L, the HCW acceleration of a free body at p_L (m) moving at v_L (m/s, rate in L):
// gravity gradient plus the rotating frame's Coriolis and centrifugal terms.
Eigen::Vector3d hcw_acceleration_L(const Eigen::Vector3d& p_L_m, const Eigen::Vector3d& v_L_mps, double n_radps);

// The closed-form solution after t_s from `start`.
RelativeState hcw_propagate(const RelativeState& start, double n_radps, double t_s);

// The initial velocity that closes a natural-motion circumnavigation (the 2:1 ellipse) through
// `p_L_m`: no secular drift, y' = -2 n x at the start.
RelativeState closed_ellipse_start(const Eigen::Vector3d& p_L_m, double n_radps);

}  // namespace avt
