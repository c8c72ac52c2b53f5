#pragma once
// Parses --perturb: none, noise, delay, blur1..blurN (N the scene's highest blur_level),
// camera_noise, depth_model, or a comma list of them.
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// The items --perturb takes, as help and errors list them
// ("none, noise, delay, blur1..blur4, camera_noise, depth_model").
std::string perturbation_names();
// `scene` with the listed perturbations switched on: the paper's three in scene.perturbations,
// camera_noise and depth_model as sensors.camera.enabled and sensors.depth.enabled, keeping
// the scene's own sensor values (its defaults when it has no sensors block). Throws
// InputError naming --perturb on an unknown item.
SceneSpec with_perturbations(const std::string& list, SceneSpec scene);
// The canonical text of a scene's perturbation set ("none", "noise+delay+blur3+camera_noise").
std::string describe_perturbations(const SceneSpec& scene);

}  // namespace avt
