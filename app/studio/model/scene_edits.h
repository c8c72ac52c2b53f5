#pragma once
// Scene editor operations on a SceneSpec, and the engine's verdict on the result. They are
// plain functions so that the editor panel and the tests share them.
#include <cstdint>
#include <filesystem>
#include <string>

#include "engine/scene/scene_spec.h"

namespace avt {

// The message `avt scene validate` would print for this scene's fields ("error: FILE:
// $.camera.fov_x_deg: out of range: ..."), or "" when the engine accepts them. Meshes are
// checked when the simulation builds the scene.
std::string scene_refusal(const SceneSpec& scene);
// True when both describe the same scenario (same fields and same source folder).
bool same_scene(const SceneSpec& a, const SceneSpec& b);

// Appends a library model / a user mesh as a new target, placed clear of the others in C.
void add_library_target(SceneSpec& scene, const std::string& model);
void add_mesh_target(SceneSpec& scene, const std::filesystem::path& mesh_path);
// Removes target `index` (the scene may end with none; scene_refusal then says so).
void remove_target(SceneSpec& scene, int index);

// Applies one of the Fig. 16 presets, uniform drift or tumbling to a target (scene-format.md).
void set_motion_preset(TargetSpec& target, MotionPreset preset);
// A new seed for the scene's random draws.
void set_seed(SceneSpec& scene, std::uint64_t seed);

// The scene with its relative mesh paths rewritten for a file saved at `file`, so the copy
// still finds its meshes; source_file becomes `file`.
SceneSpec rebased_scene(const SceneSpec& scene, const std::filesystem::path& file);

}  // namespace avt
