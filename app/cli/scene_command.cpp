#include "app/cli/scene_command.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/env/compiled_world.h"
#include "engine/io/atomic_file.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_docs.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {

int scene_validate_command(const SceneOptions& o) {
  const SceneSpec scene = load_scene(o.file);
  // Every model, mesh and texture loads, without a GL context (engine/env/compiled_world.h).
  for (const std::string& warning : CompiledWorld::validate(scene)) std::fprintf(stderr, "warning: %s\n", warning.c_str());
  std::printf("%s: ok (%zu target%s, %s actuator)\n", o.file.c_str(), scene.targets.size(),
              scene.targets.size() == 1 ? "" : "s", to_string(scene.chaser.actuator));
  return 0;
}

// The page's generated tables rewritten from the field tables; the file is left alone when
// they already agree.
int scene_docs_command(const SceneOptions& o) {
  std::ifstream in(o.docs);
  if (!std::filesystem::is_regular_file(o.docs) || !in) throw InputError(o.docs, "", "cannot open the reference page");
  std::stringstream text;
  text << in.rdbuf();
  const std::string page = text.str();
  const std::string fresh = with_scene_field_tables(page);
  if (fresh != page) write_file_atomically(o.docs, fresh);
  std::printf("%s: field tables %s\n", o.docs.c_str(), fresh == page ? "up to date" : "rewritten");
  return 0;
}

}  // namespace

void add_scene_command(CLI::App& app, SceneOptions& o) {
  CLI::App* scene = app.add_subcommand("scene", "Scene file tools");
  scene->require_subcommand(1);
  CLI::App* validate = scene->add_subcommand("validate", "Check a scene file: keys, ranges, models and meshes");
  validate->add_option("file", o.file, "Scene file")->required();
  CLI::App* docs = scene->add_subcommand("docs", "Rewrite the field tables of the scene format page from the code");
  docs->add_option("file", o.docs, "Reference page with scene-fields markers")->capture_default_str();
  docs->callback([&o] { o.docs_command = true; });
}

int scene_command(const SceneOptions& o) { return o.docs_command ? scene_docs_command(o) : scene_validate_command(o); }

}  // namespace avt
