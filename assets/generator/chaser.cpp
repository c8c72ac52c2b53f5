// The chaser: a ~1 m box bus in gold foil, two solar wings and a camera on the +z face.
//
// Frame: the camera frame of OpenCV (x right, y down, z forward = the camera's optical
// axis). The bus centre is the origin; the lens sits on the +z face, the wings stretch
// along +-x, their cells face -y ("up"), and the thrusters sit on the -z face.
#include "mesh_builder.h"
#include "model_builders.h"
#include "spacecraft_parts.h"
#include "texture_painters.h"

namespace avt::assets {

Model buildChaser(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);

  // Materials: all sample the one atlas; untextured parts use its white region.
  const int foil = model.addMaterial("gold_foil", Rgb(1, 1, 1), 0.3, 40);
  const int metal = model.addMaterial("metal", Rgb(0.55, 0.56, 0.6), 0.5, 60);
  const int lens = model.addMaterial("lens", Rgb(1, 1, 1), 0.8, 120);
  const WingLook wingLook = makeWingLook(model, rng, 7, 12, Rgb(0.11, 0.17, 0.42));

  // Atlas: foil and lens glass (the wing look painted the cell grid).
  const Region foilRegion = model.atlas.allocate(128, 128);
  paintFoil(model.atlas.view(foilRegion), Rgb(0.85, 0.66, 0.25), rng);
  const Region lensRegion = model.atlas.allocate(48, 48);
  paintConcentric(model.atlas.view(lensRegion), Rgb(0.15, 0.15, 0.17), Rgb(0.02, 0.03, 0.08), 5);

  const Surface foilS{foil, foilRegion.uv}, metalS{metal, model.atlas.white().uv};
  const Surface lensS{lens, lensRegion.uv};
  MeshBuilder b(model.mesh);

  // Bus: 1.0 m x 0.9 m x 1.0 m box.
  b.box("bus", {1.0, 0.9, 1.0}, frame({0, 0, 0}), foilS);

  // Camera: a short barrel centred on the +z face (optical axis = +z through the bus
  // centre) whose front cap at z = 0.63 m carries the lens glass.
  b.lathe("camera", {{0.1, 0.5}, {0.1, 0.6}, {0.085, 0.63}}, 20, {metalS}, lensS, frame({0, 0, 0}));

  // Wings: a yoke from each side of the bus to a two-panel array; cells face -y ("up").
  const WingShape wing{2, 0.44, 0.75, 0.03, 0.02, 0.3};
  for (const double side : {1.0, -1.0}) {
    solarWing(b, wingLook, {side * 0.5, 0, 0}, {side, 0, 0}, -Eigen::Vector3d::UnitY(), wing);
  }

  // Thrusters on the -z face, and a small antenna mast on the -y face.
  for (const double x : {-0.3, 0.3}) {
    b.frustum("thruster", 0.03, 0.06, 0.08, 12, metalS, metalS,
              frame({x, 0.3, -0.54}, -Eigen::Vector3d::UnitZ()));
  }
  rod(b, "antenna", metalS, {-0.3, -0.45, 0.2}, {-0.3, -0.75, 0.2}, 0.015, 8);
  return model;
}

}  // namespace avt::assets
