#include "engine/io/mesh_import_limits.h"

#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/io/input_error.h"

namespace avt {

namespace {
// Reads one positive number from the environment, or leaves `value` as it is.
void override_from(const char* variable, double& value) {
  const char* text = std::getenv(variable);
  if (!text || !*text) return;
  char* end = nullptr;
  const double parsed = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(parsed) || parsed <= 0 || parsed > 1e7)
    throw InputError("environment", variable, std::string("must be a positive number, not \"") + text + "\"");
  value = parsed;
}
}  // namespace

MeshImportLimits MeshImportLimits::with_environment() const {
  MeshImportLimits limits = *this;
  override_from("AVT_MESH_MEMORY_MB", limits.memory_mb);
  override_from("AVT_MESH_TIME_S", limits.time_s);
  override_from("AVT_MESH_OUTPUT_MB", limits.output_mb);
  return limits;
}

}  // namespace avt
