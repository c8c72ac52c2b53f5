#include "app/eval/perturbation_list.h"

#include <sstream>

#include "engine/io/input_error.h"
#include "engine/scene/scene_fields.h"

namespace avt {

namespace {
// blur1..blurN: the levels above off that the scene field allows.
int max_blur() { return static_cast<int>(spec_field(&PerturbationSpec::blur_level).max); }
}  // namespace

std::string perturbation_names() {
  return "none, noise, delay, blur1..blur" + std::to_string(max_blur()) + ", camera_noise, depth_model";
}

SceneSpec with_perturbations(const std::string& list, SceneSpec scene) {
  PerturbationSpec& spec = scene.perturbations;
  std::stringstream stream(list);
  std::string item;
  while (std::getline(stream, item, ',')) {
    if (item == "none") continue;
    if (item == "noise") {
      spec.actuator_noise = true;
    } else if (item == "delay") {
      spec.time_delay = true;
    } else if (item.size() == 5 && item.rfind("blur", 0) == 0 && item[4] >= '1' && item[4] - '0' <= max_blur()) {
      spec.blur_level = item[4] - '0';
    } else if (item == "camera_noise") {
      scene.sensors.camera.enabled = true;
    } else if (item == "depth_model") {
      scene.sensors.depth.enabled = true;
    } else {
      throw InputError("command line", "--perturb",
                       "unknown perturbation \"" + item + "\" (valid: " + perturbation_names() + ", comma-separated)");
    }
  }
  return scene;
}

std::string describe_perturbations(const SceneSpec& scene) {
  const PerturbationSpec& spec = scene.perturbations;
  std::string text;
  const auto add = [&](const std::string& part) { text += (text.empty() ? "" : "+") + part; };
  if (spec.actuator_noise) add("noise");
  if (spec.time_delay) add("delay");
  if (spec.blur_level > 0) add("blur" + std::to_string(spec.blur_level));
  if (scene.sensors.camera.enabled) add("camera_noise");
  if (scene.sensors.depth.enabled) add("depth_model");
  return text.empty() ? "none" : text;
}

}  // namespace avt
