#include "app/cli/scene_command.h"

#include <cstdio>

#include "engine/env/compiled_world.h"
#include "engine/scene/scene_json.h"

namespace avt {

void add_scene_command(CLI::App& app, SceneOptions& o) {
  CLI::App* scene = app.add_subcommand("scene", "Scene file tools");
  scene->require_subcommand(1);
  CLI::App* validate = scene->add_subcommand("validate", "Check a scene file: keys, ranges, models and meshes");
  validate->add_option("file", o.file, "Scene file")->required();
}

int scene_validate_command(const SceneOptions& o) {
  const SceneSpec scene = load_scene(o.file);
  // Every model, mesh and texture loads, without a GL context (engine/env/compiled_world.h).
  for (const std::string& warning : CompiledWorld::validate(scene)) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  std::printf("%s: ok (%zu target%s, %s actuator)\n", o.file.c_str(), scene.targets.size(),
              scene.targets.size() == 1 ? "" : "s", to_string(scene.chaser.actuator));
  return 0;
}

}  // namespace avt
