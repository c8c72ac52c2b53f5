// Curved pieces of lathe profiles: arcs (domes, spherical heat shields, dishes) and
// rocket-nozzle bells, appended point by point to a profile.
#pragma once

#include <vector>

#include "mesh_builder.h"

namespace avt::assets {

// Appends `steps` points of the elliptic arc (rc + ar cos a, zc + az sin a) for a from a0
// (exclusive) to a1 (inclusive), in radians; use includeStart to add the point at a0 too.
// The points are smooth; a radius within 1 um of 0 becomes an exact apex.
void appendArc(std::vector<ProfilePoint>& profile, double rc, double zc, double ar, double az,
               double a0, double a1, int steps, bool includeStart = false, int surface = -1);

// Appends a bell nozzle from its exit (r = exitR at zExit) to its throat (throatR at zThroat),
// `steps` smooth points, exit included; the bell flares fastest near the throat.
void appendBell(std::vector<ProfilePoint>& profile, double exitR, double zExit, double throatR,
                double zThroat, int steps, int surface = -1);

}  // namespace avt::assets
