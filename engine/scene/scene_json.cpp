#include "engine/scene/scene_json.h"

#include <type_traits>

#include "engine/io/atomic_file.h"
#include "engine/io/json_reader.h"
#include "engine/scene/enum_names.h"
#include "engine/scene/scene_fields.h"
#include "engine/scene/scene_validation.h"

namespace avt {

namespace {

// One field from the reader, range-checked by its table row.
template <typename S, typename T>
void read_value(JsonReader& in, const SpecField<S>& f, T& value) {
  if constexpr (std::is_same_v<T, double>) {
    in.number(f.key, value, f.min, f.max);
  } else if constexpr (std::is_same_v<T, int>) {
    in.integer(f.key, value, static_cast<int>(f.min), static_cast<int>(f.max));
  } else if constexpr (std::is_same_v<T, std::uint64_t>) {
    in.unsigned_integer(f.key, value);
  } else if constexpr (std::is_same_v<T, bool>) {
    in.boolean(f.key, value);
  } else if constexpr (std::is_same_v<T, std::string>) {
    in.string(f.key, value);
  } else if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
    in.vec3(f.key, value, f.min, f.max);
  } else {
    in.choice(f.key, value, enum_names(T{}));
  }
}

// Every field of S's table in order, each rule after the field it follows. Nested objects
// and the unknown-key check are the caller's.
template <typename S>
void read_fields(JsonReader& in, S& spec) {
  for (const SpecField<S>& f : spec_fields<S>()) {
    std::visit([&](auto member) { read_value(in, f, spec.*member); }, f.member);
    for (const SpecRule<S>& rule : spec_rules<S>())
      if (std::string_view(rule.after_key) == f.key && !rule.holds(spec)) in.fail(rule.key, rule.message);
  }
}

// A whole object without nested ones: its fields, then no key left over.
template <typename S>
void read_object(JsonReader in, S& spec) {
  read_fields(in, spec);
  in.reject_unknown_keys();
}

LightingSpec read_lighting(JsonReader in) {
  LightingSpec l;
  read_fields(in, l);
  if (auto earth = in.object("earth")) read_object(*earth, l.earth);
  if (auto eclipse = in.object("eclipse")) read_object(*eclipse, l.eclipse);
  in.reject_unknown_keys();
  return l;
}

RandomisationSpec read_randomisation(JsonReader in) {
  RandomisationSpec r;
  if (auto lighting = in.object("lighting")) read_object(*lighting, r.lighting.emplace());
  in.reject_unknown_keys();
  return r;
}

TargetSpec read_target(JsonReader in) {
  TargetSpec t;
  read_fields(in, t);
  if (auto initial = in.object("initial")) read_object(*initial, t.initial);
  in.reject_unknown_keys();
  return t;
}

// One field as JSON: choices by name, vec3 as [x, y, z].
template <typename T>
nlohmann::json json_value(const T& value) {
  if constexpr (std::is_same_v<T, Eigen::Vector3d>)
    return {value.x(), value.y(), value.z()};
  else if constexpr (std::is_enum_v<T>)
    return name_of(value, enum_names(T{}));
  else
    return value;
}

// S's fields as a JSON object; strings marked omit_empty only when set.
template <typename S>
nlohmann::json fields_json(const S& spec) {
  nlohmann::json object = nlohmann::json::object();
  for (const SpecField<S>& f : spec_fields<S>())
    std::visit(
        [&](auto member) {
          const auto& value = spec.*member;
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::string>)
            if (f.omit_empty && value.empty()) return;
          object[f.key] = json_value(value);
        },
        f.member);
  return object;
}

// $.sensors: three optional objects, no fields of its own.
SensorsSpec read_sensors(JsonReader in) {
  SensorsSpec s;
  if (auto c = in.object("camera")) read_object(*c, s.camera);
  if (auto d = in.object("depth")) read_object(*d, s.depth);
  if (auto r = in.object("randomise")) read_object(*r, s.randomise);
  in.reject_unknown_keys();
  return s;
}

}  // namespace

SceneSpec scene_from_json(const nlohmann::json& document, const std::string& file_label) {
  SceneSpec scene;
  JsonReader in(document, file_label, "$");
  read_fields(in, scene);
  if (auto c = in.object("chaser")) read_object(*c, scene.chaser);
  if (auto c = in.object("camera")) read_object(*c, scene.camera);
  for (const auto& [element, path] : in.array("targets"))
    scene.targets.push_back(read_target(JsonReader(*element, file_label, path)));
  if (scene.targets.empty()) in.fail("targets", "needs at least one target");
  if (auto p = in.object("perturbations")) read_object(*p, scene.perturbations);
  if (auto s = in.object("sensors")) scene.sensors = read_sensors(*s);
  if (auto e = in.object("episode")) read_object(*e, scene.episode);
  if (auto m = in.object("mesh_import")) read_object(*m, scene.mesh_import);
  if (auto l = in.object("lighting")) scene.lighting = read_lighting(*l);
  if (auto r = in.object("randomisation")) scene.randomisation = read_randomisation(*r);
  if (auto o = in.object("orbit")) read_object(*o, scene.orbit);
  in.reject_unknown_keys();
  check_lighting_orbit(scene, file_label);
  return scene;
}

nlohmann::json scene_to_json(const SceneSpec& s) {
  nlohmann::json targets = nlohmann::json::array();
  for (const TargetSpec& t : s.targets) {
    nlohmann::json target = fields_json(t);
    target["initial"] = fields_json(t.initial);
    targets.push_back(target);
  }
  nlohmann::json scene = fields_json(s);
  scene["chaser"] = fields_json(s.chaser);
  scene["camera"] = fields_json(s.camera);
  scene["targets"] = targets;
  scene["perturbations"] = fields_json(s.perturbations);
  scene["sensors"] = {{"camera", fields_json(s.sensors.camera)},
                      {"depth", fields_json(s.sensors.depth)},
                      {"randomise", fields_json(s.sensors.randomise)}};
  scene["episode"] = fields_json(s.episode);
  scene["mesh_import"] = fields_json(s.mesh_import);
  // Only when present: a scene saved without them keeps the paper's sky.
  if (s.lighting) {
    nlohmann::json lighting = fields_json(*s.lighting);
    lighting["earth"] = fields_json(s.lighting->earth);
    lighting["eclipse"] = fields_json(s.lighting->eclipse);
    scene["lighting"] = lighting;
  }
  if (!s.randomisation.empty()) {
    nlohmann::json randomisation = nlohmann::json::object();
    if (s.randomisation.lighting) randomisation["lighting"] = fields_json(*s.randomisation.lighting);
    scene["randomisation"] = randomisation;
  }
  // Written only when in use, so free-floating scenes save as before.
  if (s.orbit.model != OrbitModel::Free) scene["orbit"] = fields_json(s.orbit);
  return scene;
}

SceneSpec load_scene(const std::filesystem::path& path) {
  SceneSpec scene = scene_from_json(read_json_file(path, "scene file"), path.string());
  scene.source_file = path;
  return scene;
}

void save_scene(const SceneSpec& scene, const std::filesystem::path& path) {
  write_file_atomically(path, scene_to_json(scene).dump(2) + "\n");
}

}  // namespace avt
