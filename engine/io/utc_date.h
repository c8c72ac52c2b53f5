#pragma once
// UTC dates as a scene writes them (ISO 8601: "2026-06-21", "2026-06-21T12:30:00Z",
// "2026-06-21T12:30:00.25Z"), read into a Julian date for the solar ephemeris
// (engine/orbit/sun_ephemeris.h).
#include <optional>
#include <string_view>

namespace avt {

// days, the Julian date of an ISO 8601 UTC date, with an optional time of day ("T" or a space,
// then HH:MM, :SS and a fraction optional, a trailing "Z" optional); nullopt when it is not one.
std::optional<double> julian_date_utc(std::string_view iso);

}  // namespace avt
