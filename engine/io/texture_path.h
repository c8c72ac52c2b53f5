#pragma once
// Finds the file a material names, as exporters write it: Windows separators (".\wall.jpg",
// "textures\wall.jpg"), absolute paths from the exporting machine, and another case than the
// file on disk ("WALL.JPG" for "wall.jpg").
#include <filesystem>
#include <optional>
#include <string>

namespace avt {

// The existing file `name` means, looked for in this order:
//   1. the path as written (backslashes made separators), relative to `mesh_folder`;
//   2. the same path matched case-insensitively, component by component, under `mesh_folder`;
//   3. its file name alone, case-insensitively, in `mesh_folder`.
// std::nullopt when none exists.
std::optional<std::filesystem::path> resolve_texture_path(const std::filesystem::path& mesh_folder,
                                                          const std::string& name);

}  // namespace avt
