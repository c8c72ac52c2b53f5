#pragma once
// The reference tables of docs/scene-format.md, generated from the field tables
// (engine/scene/scene_fields.h). `avt scene docs` writes them; a test fails when the page
// and the tables disagree.
#include <string>

namespace avt {

// `markdown` with each block between "<!-- scene-fields: SECTION -->" and
// "<!-- /scene-fields -->" replaced by SECTION's table. SECTION is one of: top, chaser,
// camera, targets, initial, perturbations, sensors.camera, sensors.depth, sensors.randomise,
// episode, mesh_import. Throws std::runtime_error
// on an unknown section or an unclosed block.
std::string with_scene_field_tables(const std::string& markdown);

}  // namespace avt
