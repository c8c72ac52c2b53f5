// Space stations: pressurised cylindrical modules, a truss, large solar wings, radiators.
//
// 1: ISS-like: a lattice truss along x with four long wings at its ends, a row of modules
//    along y beneath it, radiators hanging from the truss.
// 2: Mir-like: a stepped core module along z, a spherical docking node with radial
//    modules, wing pairs on the core and on a radial module.
// 3: Skylab-like: a wide workshop with a gold sunshade and two big wings, a docking adapter
//    and a telescope mount with four "windmill" wings.
#include <cmath>

#include "mesh_builder.h"
#include "model_builders.h"
#include "spacecraft_parts.h"
#include "texture_painters.h"

namespace avt::assets {

namespace {

struct StationLook {
  Surface module;    // module skin (MMOD blankets, windows)
  Surface end;       // module end caps and hatches
  Surface truss;     // lattice
  Surface radiator;  // white radiator with tubes
  Surface dark;      // rings, ports (Kd on white)
  Surface foil;      // thermal shields
};

StationLook paintLook(Model& model, Rng& rng, const Rgb& skinRgb, const Rgb& foilRgb) {
  const int skin = model.addMaterial("module_skin", Rgb(1, 1, 1), 0.25, 30);
  const int metal = model.addMaterial("structure", Rgb(1, 1, 1), 0.4, 40);
  const int radiator = model.addMaterial("radiator", Rgb(1, 1, 1), 0.3, 30);
  const int dark = model.addMaterial("ring", Rgb(0.3, 0.3, 0.32), 0.4, 40);
  const int foil = model.addMaterial("foil", Rgb(1, 1, 1), 0.35, 40);

  const Region skinRegion = model.atlas.allocate(128, 96);
  cv::Mat skinView = model.atlas.view(skinRegion);
  paintPanelGrid(skinView, skinRgb, skinRgb * 0.78, 8, 4);
  paintWindows(skinView(cv::Rect(0, 0, 32, 96)), 0.5, 1, 0.06, Rgb(0.05, 0.07, 0.12));
  paintMottle(skinView, rng, 0.05);
  const Region endRegion = model.atlas.allocate(48, 48);
  paintConcentric(model.atlas.view(endRegion), skinRgb * 0.9, Rgb(0.35, 0.35, 0.37), 4);
  const Region trussRegion = model.atlas.allocate(240, 24);
  paintLattice(model.atlas.view(trussRegion), 14, Rgb(0.75, 0.75, 0.74), Rgb(0.12, 0.12, 0.13));
  const Region radiatorRegion = model.atlas.allocate(64, 64);
  paintRadiator(model.atlas.view(radiatorRegion), Rgb(0.93, 0.93, 0.92), 10);
  const Region foilRegion = model.atlas.allocate(96, 64);
  paintFoil(model.atlas.view(foilRegion), foilRgb, rng);
  return {{skin, skinRegion.uv},         {metal, endRegion.uv},          {metal, trussRegion.uv},
          {radiator, radiatorRegion.uv}, {dark, model.atlas.white().uv}, {foil, foilRegion.uv}};
}

// A cylindrical module of `radius` and `length` along `axis`, centred at `centre`, with a
// dark berthing ring at each end.
void module(MeshBuilder& b, const StationLook& look, const Eigen::Vector3d& centre,
            const Eigen::Vector3d& axis, double radius, double length, int segments) {
  const double h = 0.5 * length, ring = 0.04;
  const std::vector<ProfilePoint> p{
      {radius * 0.7, -h, false, 1}, {radius * 0.7, -h + ring, false}, {radius, -h + ring, false, 0},
      {radius, h - ring, false, 1}, {radius * 0.7, h - ring, false},  {radius * 0.7, h}};
  b.lathe("module", p, segments, {look.module, look.dark}, look.end, frame(centre, axis));
}

Model issLike(const std::string& name) {
  Rng rng(name);
  Model model(name, 512, 256);
  const StationLook look = paintLook(model, rng, Rgb(0.9, 0.9, 0.88), Rgb(0.85, 0.66, 0.26));
  const WingLook wings =
      makeWingLook(model, rng, 14, 7, Rgb(0.50, 0.36, 0.14));  // ISS-like amber cells
  MeshBuilder b(model.mesh);
  const int n = 20;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // Truss along x, 3.9 m.
  b.box("truss", {3.9, 0.16, 0.16}, frame({0, 0, 0}), look.truss);
  // Four long wings: at each truss end one towards +y and one towards -y, cells facing +z.
  const WingShape shape{2, 0.7, 0.36, 0.02, 0.02, 0.1};
  for (const double sx : {1.0, -1.0})
    for (const double sy : {1.0, -1.0})
      solarWing(b, wings, {sx * 1.72, sy * 0.08, 0}, sy * y, z, shape);
  // Modules in a row along y beneath the truss: lab, node, service module.
  module(b, look, {0, -0.8, -0.3}, y, 0.22, 1.0, n);
  module(b, look, {0, 0.0, -0.3}, y, 0.25, 0.6, n);
  module(b, look, {0, 0.85, -0.3}, y, 0.2, 1.1, n);
  module(b, look, {0, 0.0, -0.8}, -z, 0.16, 0.5, n);  // nadir module on the node
  // Radiators hanging from the truss, and the service module's small wings.
  for (const double sx : {1.0, -1.0}) {
    b.panel("radiator", {0.55, 0.7, 0.03}, frame({sx * 0.75, 0, -0.43}, y, x), look.radiator,
            look.radiator, look.dark);
  }
  const WingShape small{1, 0.45, 0.3, 0.02, 0.0, 0.1};
  for (const double sx : {1.0, -1.0}) solarWing(b, wings, {sx * 0.2, 1.1, -0.3}, sx * x, z, small);
  return model;
}

Model mirLike(const std::string& name) {
  Rng rng(name);
  Model model(name, 512, 256);
  const StationLook look = paintLook(model, rng, Rgb(0.86, 0.88, 0.84), Rgb(0.8, 0.8, 0.82));
  const WingLook wings = makeWingLook(model, rng, 8, 8, Rgb(0.11, 0.17, 0.42));
  MeshBuilder b(model.mesh);
  const int n = 20;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // Stepped core module: wide work compartment, conical step, narrow transfer section.
  const std::vector<ProfilePoint> core{{0.2, -1.35, false, 1}, {0.2, -1.3, false},
                                       {0.32, -1.3, false, 0}, {0.32, -0.2, false, 1},
                                       {0.22, 0.0, false, 0},  {0.22, 0.55, false}};
  b.lathe("core", core, n, {look.module, look.dark}, look.end, frame({0, 0, 0}));
  // Spherical docking node and its modules: two radial ones (+-x) and one forward (+z).
  b.sphere("node", 0.28, 8, 16, look.module, frame({0, 0, 0.8}));
  module(b, look, {0.86, 0, 0.8}, x, 0.2, 1.2, n);
  module(b, look, {-0.76, 0, 0.8}, -x, 0.2, 1.0, n);
  module(b, look, {0, 0, 1.35}, z, 0.18, 0.6, n);
  module(b, look, {0, 0, -1.75}, -z, 0.22, 0.8, n);  // docked module at the aft port
  // Wing pairs on the core (+-y) and on the +x radial module (+-y).
  const WingShape coreWing{2, 0.55, 0.5, 0.03, 0.02, 0.1};
  for (const double sy : {1.0, -1.0})
    solarWing(b, wings, {0, sy * 0.32, -0.75}, sy * y, x, coreWing);
  const WingShape moduleWing{1, 0.6, 0.4, 0.03, 0.0, 0.1};
  for (const double sy : {1.0, -1.0})
    solarWing(b, wings, {1.2, sy * 0.2, 0.8}, sy * y, z, moduleWing);
  // A radiator on the transfer section.
  b.panel("radiator", {0.4, 0.5, 0.03}, frame({0, 0.35, 0.3}, z, y), look.radiator, look.radiator,
          look.dark);
  return model;
}

Model skylabLike(const std::string& name) {
  Rng rng(name);
  Model model(name, 512, 256);
  const StationLook look = paintLook(model, rng, Rgb(0.92, 0.92, 0.9), Rgb(0.88, 0.62, 0.22));
  const WingLook wings = makeWingLook(model, rng, 14, 9, Rgb(0.10, 0.15, 0.40));
  MeshBuilder b(model.mesh);
  const int n = 28;
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  // Orbital workshop: wide cylinder with an aft skirt and a forward dome step.
  const std::vector<ProfilePoint> workshop{
      {0.5, -1.5, false, 1}, {0.55, -1.4, false, 0}, {0.55, 0.25, false, 1}, {0.32, 0.4, false}};
  b.lathe("workshop", workshop, n, {look.module, look.dark}, look.end, frame({0, 0, 0}));
  // Gold sunshade over the workshop's +y side.
  b.panel("sunshade", {0.9, 1.3, 0.02}, frame({0, 0.57, -0.6}, y, x), look.foil, look.foil,
          look.foil);
  // Two big wings along +-x, cells facing +y.
  const WingShape big{1, 1.15, 0.75, 0.03, 0.0, 0.12};
  for (const double sx : {1.0, -1.0}) solarWing(b, wings, {sx * 0.55, 0, -0.7}, sx * x, y, big);
  // Docking adapter with an axial port.
  module(b, look, {0, 0, 0.75}, z, 0.3, 0.7, n);
  module(b, look, {0, 0, 1.22}, z, 0.14, 0.24, 16);
  // Telescope mount beside the adapter: an octagonal canister with four windmill wings.
  const Eigen::Vector3d atm(0, -0.62, 0.8);
  b.lathe("telescope_mount", {{0.28, -0.3}, {0.28, 0.3}}, 8, {look.foil}, look.end, frame(atm),
          false);
  rod(b, "atm_strut", look.dark, {0, -0.3, 0.8}, {0, -0.34, 0.8}, 0.05, 8);
  const WingShape windmill{1, 0.55, 0.32, 0.02, 0.0, 0.18};
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 4 + k * M_PI / 2;
    const Eigen::Vector3d along(std::cos(a), std::sin(a), 0);
    solarWing(b, wings, atm + 0.28 * along + Eigen::Vector3d(0, 0, 0.25), along, z, windmill);
  }
  return model;
}

}  // namespace

Model buildStation(const std::string& name, int variant) {
  switch (variant) {
    case 1:
      return issLike(name);
    case 2:
      return mirLike(name);
    default:
      return skylabLike(name);
  }
}

}  // namespace avt::assets
