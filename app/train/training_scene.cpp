#include "app/train/training_scene.h"

#include <sstream>

#include "app/common/library_scene.h"
#include "app/train/reward_variant.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/scene/scene_json.h"
#include "engine/scene/enum_names.h"

namespace avt {

std::vector<std::string> target_models(const std::string& choice) {
  const TargetLibrary& library = TargetLibrary::shipped();
  std::vector<std::string> names;
  if (choice == "train" || choice == "eval" || choice == "all") {
    for (const LibraryEntry& entry : library.split(choice)) names.push_back(entry.name);
    return names;
  }
  const std::string single = "single:";
  std::stringstream list(choice.rfind(single, 0) == 0 ? choice.substr(single.size()) : choice);
  for (std::string name; std::getline(list, name, ',');) {
    if (!library.find(name))
      throw InputError("command line", "--targets",
                       "must be train, eval, all, single:NAME, a comma list of models or scene; unknown model \"" +
                           name + "\" (library: " + library.names() + ")");
    names.push_back(name);
  }
  if (names.empty()) throw InputError("command line", "--targets", "names no target");
  return names;
}

std::string target_name(const TargetSpec& t) {
  return t.model.empty() ? std::filesystem::path(t.mesh_path).stem().string() : t.model;
}

std::vector<SceneSpec> training_scenes(const TrainOptions& o) {
  SceneSpec base = load_scene(o.scene);
  base.chaser.actuator = parse_actuator(o.actuator, "command line", "--actuator");
  apply_reward_variant(o.reward, base.episode);
  base.episode.max_steps = o.max_steps;
  if (o.targets == "scene") return {base};
  std::vector<SceneSpec> scenes;
  for (const std::string& name : target_models(o.targets)) scenes.push_back(scene_with_model(base, name));
  return scenes;
}

}  // namespace avt
