#pragma once
// The Earth's shadow: how much of the sun a point near the Earth sees. Cylindrical: all or
// nothing, the shadow a cylinder of the Earth's radius behind it. Conical: the sun a disc of
// angular radius 0.2666 deg (its mean apparent radius at 1 AU) partly or wholly hidden by the
// Earth's disc, the umbra and penumbra of Montenbruck & Gill, Satellite Orbits, sec. 3.4.2
// (the sun at infinity: its parallax across the Earth, 0.003 deg, is ignored).
#include <Eigen/Core>
#include <numbers>

namespace avt {

inline constexpr double kSunAngularRadius_rad = 0.2666 * std::numbers::pi / 180.0;  // rad

// Unitless, 1 in sunlight, 0 in the shadow, for a point at r_E_m (m, from the Earth's centre)
// and the sun towards to_sun_E (unit).
double cylindrical_sun_factor(const Eigen::Vector3d& r_E_m, const Eigen::Vector3d& to_sun_E);
// Unitless in [0, 1], the visible fraction of the sun's disc: 0 in the umbra, between 0 and 1 in
// the penumbra.
double conical_sun_factor(const Eigen::Vector3d& r_E_m, const Eigen::Vector3d& to_sun_E,
                          double sun_radius_rad = kSunAngularRadius_rad);

}  // namespace avt
