#pragma once
// Small inline scenes for engine tests: one box target (tests/testdata/box.obj, 2 x 1 x 0.5 m).
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt::testing {

inline std::string testdata(const std::string& name) { return std::string(AVT_SOURCE_DIR) + "/tests/testdata/" + name; }

// The box held still at p_C_T (m) with attitude rpy (deg) and spin (deg/s), chaser in force mode.
inline SceneSpec box_scene(Eigen::Vector3d p_C_T = {0, 0, 5}, Eigen::Vector3d attitude_deg = {0, 0, 0},
                           Eigen::Vector3d spin_degps = {0, 0, 0}) {
  SceneSpec scene;
  scene.name = "test_box";
  scene.source_file = testdata("inline.json");
  TargetSpec target;
  target.mesh_path = "box.obj";
  target.mass_kg = 100;
  target.initial.random = false;
  target.initial.p_C_T_m = p_C_T;
  target.initial.attitude_deg = attitude_deg;
  target.initial.w_T_degps = spin_degps;
  scene.targets.push_back(target);
  return scene;
}

// The box drawn from the paper's random initial-state distribution.
inline SceneSpec random_box_scene() {
  SceneSpec scene = box_scene();
  scene.targets[0].initial.random = true;
  return scene;
}

// Every perturbation on and a tumbling, drifting box: all of an episode's state is in play
// (snapshot and free-step tests).
inline SceneSpec perturbed_box_scene() {
  SceneSpec scene = box_scene({0.4, -0.3, 6}, {10, 20, 30}, {15, 40, 20});
  scene.targets[0].initial.v_C_T_mps = {0.05, -0.02, 0.03};
  scene.targets[0].tumble = true;
  scene.perturbations.actuator_noise = true;
  scene.perturbations.time_delay = true;
  scene.perturbations.blur_level = 2;
  return scene;
}

}  // namespace avt::testing
