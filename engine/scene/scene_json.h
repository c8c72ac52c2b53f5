#pragma once
// Scene files: JSON <-> SceneSpec, validated field by field (docs/scene-format.md).
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/scene/scene_spec.h"

namespace avt {

// Parses and validates; throws InputError naming `file_label` and the JSON path.
SceneSpec scene_from_json(const nlohmann::json& document, const std::string& file_label);
nlohmann::json scene_to_json(const SceneSpec& scene);

// Reads a scene file; malformed JSON, unknown keys and out-of-range values throw InputError.
SceneSpec load_scene(const std::filesystem::path& path);
// Writes atomically (temporary name, then rename).
void save_scene(const SceneSpec& scene, const std::filesystem::path& path);

}  // namespace avt
