#pragma once
// The studio: one UI frame loop over a platform (window or offscreen), the model, the panels,
// and the simulation thread. Both modes run exactly this loop and its drawing code.
#include <memory>
#include <optional>

#include "app/studio/studio_options.h"

namespace avt {

// Runs the studio until the window closes, the script ends or --frames is reached.
// Throws InputError for bad input (scene, script, agent) and std::runtime_error otherwise.
int run_studio(const StudioOptions& options);

}  // namespace avt
