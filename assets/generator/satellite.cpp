// Satellites: a foil-wrapped box bus, solar wings with a cell grid, dish and rod antennas.
//
// Frame: antennas and instruments point to +z (the Earth deck), wings stretch along x.
// 1: GEO communications satellite, gold foil, two 2-panel wings, a big and a small dish.
// 2: Earth-observation satellite, silver foil, one 3-panel wing, telescope, rod antennas.
// 3: Navigation satellite, amber foil with white radiators, two square wings, a ring of
//    helix antennas around a horn.
#include <cmath>

#include "mesh_builder.h"
#include "model_builders.h"
#include "spacecraft_parts.h"
#include "texture_painters.h"

namespace avt::assets {

namespace {

// Materials and regions every satellite uses besides its wings.
struct SatelliteLook {
  Surface foil;      // bus blanket
  Surface radiator;  // optical solar reflector panels
  Surface white;     // dish reflectors, Kd white
  Surface metal;     // struts, rods, feeds
  Surface dark;      // baffles and black parts
  Surface glass;     // concentric lens / aperture
};

SatelliteLook paintLook(Model& model, Rng& rng, const Rgb& foilRgb) {
  const int foil = model.addMaterial("foil", Rgb(1, 1, 1), 0.35, 40);
  const int radiator = model.addMaterial("radiator", Rgb(1, 1, 1), 0.6, 80);
  const int white = model.addMaterial("reflector", Rgb(0.92, 0.92, 0.9), 0.15, 15);
  const int metal = model.addMaterial("metal", Rgb(0.62, 0.62, 0.65), 0.5, 50);
  const int dark = model.addMaterial("black", Rgb(0.08, 0.08, 0.09), 0.2, 20);
  const int glass = model.addMaterial("aperture", Rgb(1, 1, 1), 0.8, 100);

  const Region foilRegion = model.atlas.allocate(128, 128);
  paintFoil(model.atlas.view(foilRegion), foilRgb, rng);
  const Region radiatorRegion = model.atlas.allocate(64, 64);
  paintSolarCells(model.atlas.view(radiatorRegion), 8, 8, Rgb(0.85, 0.86, 0.9),
                  rng);  // mirror tiles
  const Region glassRegion = model.atlas.allocate(48, 48);
  paintConcentric(model.atlas.view(glassRegion), Rgb(0.2, 0.2, 0.22), Rgb(0.02, 0.02, 0.05), 5);
  const UvRect& plain = model.atlas.white().uv;
  return {{foil, foilRegion.uv}, {radiator, radiatorRegion.uv}, {white, plain}, {metal, plain},
          {dark, plain},         {glass, glassRegion.uv}};
}

Model communications(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const SatelliteLook look = paintLook(model, rng, Rgb(0.86, 0.66, 0.26));
  const WingLook wings = makeWingLook(model, rng, 10, 15, Rgb(0.10, 0.15, 0.40));
  MeshBuilder b(model.mesh);
  // Bus: radiators on the wing faces (+-x), foil elsewhere.
  b.box("bus", {1.0, 1.0, 1.3}, frame({0, 0, 0}),
        BoxSurfaces{look.radiator, look.radiator, look.foil, look.foil, look.foil, look.foil});
  // Two wings along +-x, cells facing +y.
  const WingShape shape{2, 0.58, 0.9, 0.03, 0.02, 0.2};
  for (const double side : {1.0, -1.0})
    solarWing(b, wings, {side * 0.5, 0, 0}, {side, 0, 0}, Eigen::Vector3d::UnitY(), shape);
  // A big dish on a boom off the +y side, a small one on the Earth deck, an omni rod.
  rod(b, "dish_boom", look.metal, {0, 0.5, 0.4}, {0, 0.8, 0.55}, 0.02, 6);
  dishAntenna(b, look.white, look.metal, look.metal, {0, 0.82, 0.56}, Eigen::Vector3d(0, 0.5, 1),
              0.45, 0.1, 28);
  dishAntenna(b, look.white, look.metal, look.metal, {0.25, -0.2, 0.65},
              Eigen::Vector3d(0, -0.2, 1), 0.2, 0.05, 16);
  rod(b, "omni", look.metal, {-0.3, -0.3, 0.65}, {-0.3, -0.3, 1.0}, 0.012, 6);
  b.frustum("apogee_engine", 0.08, 0.14, 0.2, 12, look.dark, look.dark,
            frame({0, 0, -0.75}, -Eigen::Vector3d::UnitZ()));
  return model;
}

Model earthObservation(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const SatelliteLook look = paintLook(model, rng, Rgb(0.78, 0.78, 0.80));
  const WingLook wings = makeWingLook(model, rng, 11, 13, Rgb(0.16, 0.12, 0.34));
  MeshBuilder b(model.mesh);
  b.box("bus", {0.9, 0.8, 1.1}, frame({0, 0, 0}),
        BoxSurfaces{look.foil, look.foil, look.radiator, look.foil, look.foil, look.foil});
  // One long wing on -x, canted towards the sun.
  const WingShape shape{3, 0.7, 0.8, 0.03, 0.02, 0.3};
  solarWing(b, wings, {-0.45, 0, 0.2}, {-1, 0, 0}, Eigen::Vector3d(0, 0.5, -1), shape);
  // Telescope on the Earth deck: a barrel with a black baffle and a dark aperture.
  b.lathe("telescope", {{0.26, 0.55}, {0.26, 1.0}, {0.3, 1.1}}, 20, {look.foil}, look.glass,
          frame({0.1, 0.05, 0}));
  // Star trackers and S-band rods.
  b.box("star_tracker", {0.12, 0.12, 0.18},
        frame({-0.3, -0.3, 0.6}, Eigen::Vector3d(-0.3, -0.3, 1)), look.dark);
  rod(b, "s_band", look.metal, {0.3, -0.4, -0.55}, {0.3, -0.4, -0.9}, 0.012, 6);
  rod(b, "s_band", look.metal, {-0.3, -0.4, -0.55}, {-0.3, -0.4, -0.9}, 0.012, 6);
  dishAntenna(b, look.white, look.metal, look.metal, {0.45, 0.2, -0.3}, Eigen::Vector3d(1, 0, -0.5),
              0.16, 0.04, 16);
  return model;
}

Model navigation(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const SatelliteLook look = paintLook(model, rng, Rgb(0.72, 0.45, 0.18));
  const WingLook wings = makeWingLook(model, rng, 10, 15, Rgb(0.09, 0.12, 0.30));
  MeshBuilder b(model.mesh);
  b.box("bus", {1.1, 1.1, 1.2}, frame({0, 0, 0}),
        BoxSurfaces{look.foil, look.foil, look.radiator, look.radiator, look.foil, look.foil});
  // Two wings of two square panels along +-x, cells facing -y.
  const WingShape shape{2, 0.62, 0.95, 0.03, 0.02, 0.12};
  for (const double side : {1.0, -1.0})
    solarWing(b, wings, {side * 0.55, 0, 0}, {side, 0, 0}, -Eigen::Vector3d::UnitY(), shape);
  // Navigation antenna: a ring of helices around a central horn on the Earth deck.
  b.frustum("horn", 0.12, 0.2, 0.25, 16, look.metal, look.glass, frame({0, 0, 0.725}));
  for (int k = 0; k < 8; ++k) {
    const double a = k * M_PI / 4;
    const Eigen::Vector3d base(0.38 * std::cos(a), 0.38 * std::sin(a), 0.6);
    rod(b, "helix", look.white, base, base + Eigen::Vector3d(0, 0, 0.32), 0.04, 8);
  }
  // Laser retro-reflector and a deployable boom with a small dish on the aft deck.
  b.box("retro_reflector", {0.2, 0.14, 0.05}, frame({0.3, 0.35, 0.625}), look.dark);
  rod(b, "boom", look.metal, {0, 0, -0.6}, {0, 0, -0.95}, 0.02, 6);
  dishAntenna(b, look.white, look.metal, look.metal, {0, 0, -0.95}, -Eigen::Vector3d::UnitZ(), 0.22,
              0.06, 20);
  return model;
}

}  // namespace

Model buildSatellite(const std::string& name, int variant) {
  switch (variant) {
    case 1:
      return communications(name);
    case 2:
      return earthObservation(name);
    default:
      return navigation(name);
  }
}

}  // namespace avt::assets
