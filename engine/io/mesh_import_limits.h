#pragma once
// The bounds a user mesh is imported under (engine/io/isolated_mesh_import.h). A scene sets
// them under "mesh_import"; AVT_MESH_MEMORY_MB, AVT_MESH_TIME_S and AVT_MESH_OUTPUT_MB
// override the scene, so an operator can tighten them for a whole cluster run.
#include <cstdint>

namespace avt {

struct MeshImportLimits {
  double memory_mb = 2048;  // MB, resident memory the importer may grow by
  double time_s = 10;       // s, CPU time and wall time of one import
  double output_mb = 1024;  // MB, size of the arrays it may send back

  // These limits with any AVT_MESH_* variable of the environment applied; a variable that is
  // not a positive number is an InputError naming it.
  MeshImportLimits with_environment() const;
};

}  // namespace avt
