#pragma once
// The Earth's constants for orbital dynamics: mu and J2 of the EGM-96 model, the WGS-84
// equatorial radius. E is the Earth-centred inertial frame, z along the Earth's axis.
namespace avt {

inline constexpr double kEarthMu_m3ps2 = 3.986004418e14;  // m^3/s^2, gravitational parameter
inline constexpr double kEarthRadius_m = 6378137.0;       // m, equatorial radius
inline constexpr double kEarthJ2 = 1.08263e-3;            // unitless, second zonal harmonic
inline constexpr double kEarthRotation_radps = 7.2921159e-5;  // rad/s, the Earth's sidereal spin about z of E
inline constexpr double kStandardGravity_mps2 = 9.80665;  // m/s^2, g0 of the rocket equation

}  // namespace avt
