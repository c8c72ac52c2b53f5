#include "app/common/library_scene.h"

namespace avt {

SceneSpec scene_with_model(const SceneSpec& base, const std::string& model) {
  SceneSpec scene = base;
  scene.name = base.name + "_" + model;
  scene.targets.resize(1);
  scene.targets[0].model = model;
  scene.targets[0].mesh_path.clear();
  return scene;
}

}  // namespace avt
