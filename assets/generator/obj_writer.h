// Writes a Model as <name>.obj, <name>.mtl and <name>.png into one folder.
//
// Plain Wavefront OBJ: positions, texture coordinates and normals are de-duplicated
// independently (OBJ indexes them separately), faces are grouped by material. Every
// material uses `map_Kd <name>.png`, the model's single atlas.
#pragma once

#include <filesystem>

#include "model.h"

namespace avt::assets {

void writeModel(const Model& model, const std::filesystem::path& folder);

}  // namespace avt::assets
