#pragma once
// Loads any mesh assimp reads (OBJ+MTL+PNG, STL, PLY, glTF, FBX) into one MeshData.
#include <filesystem>

#include "engine/io/mesh_data.h"

namespace avt {

// Throws InputError naming the file when it is missing, unreadable or has no triangles.
// `field` names the scene field that asked for it, for the message.
MeshData load_mesh(const std::filesystem::path& path, double scale, const std::string& field = "");

}  // namespace avt
