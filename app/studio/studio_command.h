#pragma once
// `avt studio [SCENE]`: the studio in a window, or with --offscreen replaying a UI script.
#include <CLI/CLI.hpp>

#include "app/studio/studio_options.h"

namespace avt {

void add_studio_command(CLI::App& app, StudioOptions& options);
int studio_command(const StudioOptions& options);

}  // namespace avt
