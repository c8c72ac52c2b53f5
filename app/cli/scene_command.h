#pragma once
// `avt scene validate FILE`: checks a scene file, its targets and meshes included.
#include <CLI/CLI.hpp>
#include <string>

namespace avt {

struct SceneOptions {
  std::string file;  // scene file to validate
};

void add_scene_command(CLI::App& app, SceneOptions& options);
int scene_validate_command(const SceneOptions& options);

}  // namespace avt
