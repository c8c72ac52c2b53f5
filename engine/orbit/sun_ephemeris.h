#pragma once
// Where the sun is, seen from the Earth, on a date: the Astronomical Almanac's low-precision
// formulas for the Sun (The Astronomical Almanac, section C, "Low precision formulas for the
// Sun": about 0.01 deg in direction from 1950 to 2050), and the Earth's turn under the sky
// (Greenwich mean sidereal time, Meeus, Astronomical Algorithms, eq. 12.4). E's x axis is the
// mean equinox of the date, z the Earth's axis.
#include <Eigen/Core>

namespace avt {

// Unit vector from the Earth's centre towards the sun, in E, at Julian date `jd_utc` (days).
Eigen::Vector3d sun_unit_E(double jd_utc);
// rad, the sun's declination at that date (its angle above the Earth's equator).
double sun_declination_rad(double jd_utc);
// rad in [0, 2 pi), Greenwich's meridian east of x_E (GMST): the Earth-fixed frame F (x at
// longitude 0, z north) is E turned by this angle about z.
double greenwich_angle_rad(double jd_utc);

}  // namespace avt
