#include "engine/scene/scene_validation.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <type_traits>

#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"  // range_text: the reader's messages
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_fields.h"

namespace avt {

namespace {

// A number out of its range, or not finite (which dumps as null), gives the reader's message.
void check_number(const std::string& file, const std::string& path, double value, double min, double max) {
  if (!std::isfinite(value) || value < min || value > max)
    throw InputError(file, path, "out of range: " + nlohmann::json(value).dump() + " not in " + range_text(min, max));
}

template <typename S, typename T>
void check_value(const std::string& file, const std::string& path, const SpecField<S>& f, const T& value) {
  if constexpr (std::is_same_v<T, double>) {
    check_number(file, path, value, f.min, f.max);
  } else if constexpr (std::is_same_v<T, int>) {
    if (value < f.min || value > f.max)
      throw InputError(file, path, "out of range: " + std::to_string(value) + " not in " + range_text(f.min, f.max));
  } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    for (int i = 0; i < 3; ++i) check_number(file, path + "[" + std::to_string(i) + "]", value[i], f.min, f.max);
  } else if constexpr (std::is_enum_v<T>) {
    std::string allowed;
    for (const auto& [name, option] : enum_names(T{})) {
      if (option == value) return;
      allowed += (allowed.empty() ? "" : ", ") + std::string(name);
    }
    throw InputError(file, path, "must be one of: " + allowed + " (got \"?\")");
  }
}

// S's fields and rules in reading order, so the first error is the reader's first error.
template <typename S>
void check_fields(const std::string& file, const std::string& path, const S& spec) {
  for (const SpecField<S>& f : spec_fields<S>()) {
    std::visit([&](auto member) { check_value(file, path + "." + f.key, f, spec.*member); }, f.member);
    for (const SpecRule<S>& rule : spec_rules<S>())
      if (std::string_view(rule.after_key) == f.key && !rule.holds(spec))
        throw InputError(file, path + "." + rule.key, rule.message);
  }
}

}  // namespace

void validate_scene(const SceneSpec& scene, const std::string& file) {
  // The same walk as scene_from_json: top-level fields, then each object in file order.
  check_fields(file, "$", scene);
  check_fields(file, "$.chaser", scene.chaser);
  check_fields(file, "$.camera", scene.camera);
  for (std::size_t i = 0; i < scene.targets.size(); ++i) {
    const std::string path = "$.targets[" + std::to_string(i) + "]";
    check_fields(file, path, scene.targets[i]);
    check_fields(file, path + ".initial", scene.targets[i].initial);
  }
  if (scene.targets.empty()) throw InputError(file, "$.targets", "needs at least one target");
  check_fields(file, "$.perturbations", scene.perturbations);
  check_fields(file, "$.sensors.camera", scene.sensors.camera);
  check_fields(file, "$.sensors.depth", scene.sensors.depth);
  check_fields(file, "$.sensors.randomise", scene.sensors.randomise);
  check_fields(file, "$.episode", scene.episode);
  check_fields(file, "$.mesh_import", scene.mesh_import);
  if (scene.lighting) {
    check_fields(file, "$.lighting", *scene.lighting);
    check_fields(file, "$.lighting.earth", scene.lighting->earth);
    check_fields(file, "$.lighting.eclipse", scene.lighting->eclipse);
  }
  if (scene.randomisation.lighting) check_fields(file, "$.randomisation.lighting", *scene.randomisation.lighting);
  check_fields(file, "$.orbit", scene.orbit);
  check_lighting_orbit(scene, file);
}

void check_lighting_orbit(const SceneSpec& scene, const std::string& file) {
  if (!scene.lighting) return;
  const LightingSpec& l = *scene.lighting;
  if (l.from_orbit && scene.orbit.model == OrbitModel::Free)
    throw InputError(file, "$.lighting.from_orbit", "needs an \"orbit\" block with model hcw or two_body");
  if (l.from_orbit && scene.orbit.sun_direction_E.squaredNorm() == 0 && scene.orbit.date.empty())
    throw InputError(file, "$.lighting.from_orbit", "needs the sun: orbit.sun_direction_E or orbit.date");
  if (l.eclipse.model != EclipseModel::Schedule && !l.from_orbit)
    throw InputError(file, "$.lighting.eclipse.model", "cylindrical and conical need \"from_orbit\": true");
}

}  // namespace avt
