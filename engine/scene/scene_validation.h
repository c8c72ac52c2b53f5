#pragma once
// Validation of a SceneSpec held in memory (the studio's draft), by the same field tables
// and rules the scene reader applies, so a draft is judged as its saved file would be.
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// Throws the InputError that scene_from_json(scene_to_json(scene), file_label) would throw,
// or returns when the scene's fields are acceptable. Meshes are not opened.
void validate_scene(const SceneSpec& scene, const std::string& file_label);
// The rules between the `lighting` and `orbit` blocks (a sky from the orbit needs an orbit
// model and a sun; the Earth's shadow needs that sky). Throws InputError; the reader runs it too.
void check_lighting_orbit(const SceneSpec& scene, const std::string& file_label);

}  // namespace avt
