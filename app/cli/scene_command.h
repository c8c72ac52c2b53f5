#pragma once
// `avt scene validate FILE`: checks a scene file, its targets and meshes included.
// `avt scene docs [FILE]`: rewrites the field tables of docs/scene-format.md from the code.
#include <CLI/CLI.hpp>
#include <string>

namespace avt {

struct SceneOptions {
  std::string file;                            // scene file to validate
  std::string docs = "docs/scene-format.md";   // page whose scene-fields blocks `docs` rewrites
  bool docs_command = false;                   // `avt scene docs` was given
};

void add_scene_command(CLI::App& app, SceneOptions& options);
// Runs the scene subcommand that was given.
int scene_command(const SceneOptions& options);

}  // namespace avt
