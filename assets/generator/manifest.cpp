#include "manifest.h"

#include <cstdio>

#include "atomic_file.h"

namespace avt::assets {

void writeManifest(const std::vector<ManifestEntry>& entries, const std::filesystem::path& path) {
  // Names are plain identifiers, so no JSON string escaping is needed.
  std::string out = "{\n  \"targets\": [\n";
  for (size_t i = 0; i < entries.size(); ++i) {
    const ManifestEntry& e = entries[i];
    char size[32];
    std::snprintf(size, sizeof size, "%.3f", e.sizeM);
    out += "    {\"name\": \"" + e.name + "\", \"category\": \"" + e.category +
           "\", \"split\": \"" + e.split + "\", \"file\": \"" + e.file + "\", \"size_m\": " + size +
           ", \"triangles\": " + std::to_string(e.triangles) + "}";
    out += i + 1 < entries.size() ? ",\n" : "\n";
  }
  out += "  ]\n}\n";
  writeFileAtomically(path, out);
}

}  // namespace avt::assets
