#pragma once
// Agent tests on library targets (assets/targets), when the library has been generated.
#include <filesystem>
#include <string>

#include "engine/io/target_library.h"
#include "tests/engine/test_scenes.h"

namespace avt::testing {

inline bool library_available() { return std::filesystem::exists(asset_dir() / "targets" / "manifest.json"); }

// The box scene's fixed initial state, with library model `model` as the target.
inline SceneSpec library_scene(const std::string& model, Eigen::Vector3d p_C_T,
                               Eigen::Vector3d attitude_deg = {0, 0, 0}, Eigen::Vector3d spin_degps = {0, 0, 0}) {
  SceneSpec scene = box_scene(p_C_T, attitude_deg, spin_degps);
  scene.targets[0].mesh_path.clear();
  scene.targets[0].model = model;
  return scene;
}

}  // namespace avt::testing
