// One builder per category; each lives in its own source file (asteroid.cpp, ...).
//
// A builder makes the whole model: materials, painted atlas and closed parts. `variant`
// selects the design within the category (1-based, matching the name's number), and all
// randomness comes from an Rng seeded with `name`, so a model is identical on every run.
//
// Target frame: the long or symmetry axis is +z (rocket nose, capsule apex and satellite
// antennas point to +z; heat shields and nozzles to -z). Main callers recentre targets on
// their bounding box. The chaser uses the camera frame instead (see chaser.cpp).
#pragma once

#include <string>

#include "model.h"

namespace avt::assets {

Model buildAsteroid(const std::string& name, int variant);
Model buildCapsule(const std::string& name, int variant);
Model buildRocket(const std::string& name, int variant);
Model buildSatellite(const std::string& name, int variant);
Model buildStation(const std::string& name, int variant);
Model buildChaser(const std::string& name);

}  // namespace avt::assets
