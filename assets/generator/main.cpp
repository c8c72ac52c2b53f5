// avt_asset_generator OUT_DIR
//
// Writes the 18-target library to OUT_DIR/targets/<name>/ plus OUT_DIR/targets/manifest.json,
// the chaser to OUT_DIR/chaser/ and the Earth's texture to OUT_DIR/earth/earth.png. Output is
// byte-identical across runs; every model passes mesh_check (closed outward parts, triangle budget, size) before it is written.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "catalog.h"
#include "earth_texture.h"
#include "manifest.h"
#include "mesh_check.h"
#include "model_builders.h"
#include "obj_writer.h"

namespace {

using namespace avt::assets;

// Targets: at most 2000 triangles (about 1000 rendered frames/s) and 1.5 to 4 m across.
constexpr Budget kTargetBudget{2000, 1.5, 4.0};
// Chaser: same triangle budget; a ~1 m bus with wings.
constexpr Budget kChaserBudget{2000, 1.0, 5.0};

void generate(const std::filesystem::path& out) {
  std::vector<ManifestEntry> entries;
  std::printf("%-14s %-9s %-5s %9s %7s %6s\n", "name", "category", "split", "triangles", "size_m",
              "parts");
  for (const TargetSpec& spec : targetCatalog()) {
    // Build, recentre on the bounding box, check, then write.
    Model model = spec.build(spec.name, spec.variant);
    centreOnBounds(model.mesh);
    checkModel(model, kTargetBudget);
    model.atlas.bleedGutters();
    writeModel(model, out / "targets" / spec.name);

    ManifestEntry entry{spec.name,
                        spec.category,
                        spec.heldOut ? "eval" : "train",
                        spec.name + "/" + spec.name + ".obj",
                        largestExtent(model.mesh),
                        static_cast<int>(model.mesh.triangles.size())};
    std::printf("%-14s %-9s %-5s %9d %7.3f %6zu\n", entry.name.c_str(), entry.category.c_str(),
                entry.split.c_str(), entry.triangles, entry.sizeM, model.mesh.shells.size());
    entries.push_back(entry);
  }
  writeManifest(entries, out / "targets" / "manifest.json");

  // The chaser keeps its own body frame (bus centre at the origin), so it is not recentred.
  Model chaser = buildChaser("chaser");
  checkModel(chaser, kChaserBudget);
  chaser.atlas.bleedGutters();
  writeModel(chaser, out / "chaser");
  std::printf("%-14s %-9s %-5s %9zu %7.3f %6zu\n", "chaser", "chaser", "-",
              chaser.mesh.triangles.size(), largestExtent(chaser.mesh), chaser.mesh.shells.size());

  // The Earth behind the targets: an albedo map, no mesh (the renderer ray-casts the sphere).
  writeEarthTexture(out);
  std::printf("%-14s written\n", "earth.png");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR   (e.g. %s assets)\n", argv[0], argv[0]);
    return 2;
  }
  try {
    generate(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "avt_asset_generator: %s\n", e.what());
    return 1;
  }
  return 0;
}
