#pragma once
// Imports a user mesh in a child process, so that an importer that crashes, loops or eats
// memory on a malformed file cannot take the caller (a long evaluation, the studio) down.
//
// Failure policy: every way the child can fail becomes an InputError naming the file, the
// field and the reason, within about `limits.time_s`:
//   - it crashes (a signal, or an exit without a reply): "the importer crashed (SIGSEGV)";
//   - it grows past limits.memory_mb: "the importer needed over 2048 MB";
//   - it runs past limits.time_s of CPU or wall time: "the importer took over 10 s";
//   - its arrays pass limits.output_mb: "the mesh is over 1024 MB";
//   - it sends back bytes that are not a whole mesh: "the importer sent a malformed reply".
// The file's own errors (not found, no triangles, a bad texture) come back as the InputError
// load_mesh raises. Library models are ours and trusted: they keep load_mesh, in process.
#include <filesystem>
#include <string>

#include "engine/io/mesh_data.h"
#include "engine/io/mesh_import_limits.h"

namespace avt {

MeshData import_mesh_isolated(const std::filesystem::path& path, double scale, const std::string& field,
                              const MeshImportLimits& limits);

}  // namespace avt
