// targets/manifest.json: the index of the target library that the engine loads.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace avt::assets {

struct ManifestEntry {
  std::string name;      // e.g. "asteroid_01"
  std::string category;  // asteroid | capsule | rocket | satellite | station
  std::string split;     // "train" or "eval" (held out, paper §II-C)
  std::string file;      // OBJ path relative to the manifest, e.g. "asteroid_01/asteroid_01.obj"
  double sizeM = 0.0;    // m, largest bounding-box extent
  int triangles = 0;     // triangle count of the OBJ
};

void writeManifest(const std::vector<ManifestEntry>& entries, const std::filesystem::path& path);

}  // namespace avt::assets
