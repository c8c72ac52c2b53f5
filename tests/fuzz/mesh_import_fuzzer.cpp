// A user mesh through the isolation layer (import_mesh_isolated, engine/io/isolated_mesh_import.h):
// whatever the bytes, this process gets a mesh or an InputError; the importer's crashes, loops
// and allocations stay in its child. The first byte picks the format, the rest is the file.
#include <cstddef>
#include <cstdint>

#include "engine/io/input_error.h"
#include "engine/io/isolated_mesh_import.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kExtensions[] = {"ply", "off", "obj", "stl", "gltf", "glb", "fbx", "dae", "3ds"};
  const std::string extension = kExtensions[data[0] % (sizeof kExtensions / sizeof *kExtensions)];
  const std::filesystem::path file = avt::fuzz::write_input(data + 1, size - 1, "mesh." + extension);
  // Tight bounds, so a loop or a runaway allocation costs the fuzzer little time.
  avt::MeshImportLimits limits;
  limits.memory_mb = 512;
  limits.time_s = 2;
  limits.output_mb = 64;
  try {
    const avt::MeshData mesh = avt::import_mesh_isolated(file, 1.0, "$.targets[0].mesh_path", limits);
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) __builtin_trap();
  } catch (const avt::InputError&) {
  }
  return 0;
}
