// Return capsules: a blunt body of revolution about +z with a dark ablative heat shield
// facing -z (the direction of flight on re-entry), a hatch or parachute cover at +z.
//
// 1: Apollo-like 33-degree cone, silver skin, windows, RCS quads, docking tunnel.
// 2: Soyuz-like "headlight" bell in a grey-green thermal blanket, periscope.
// 3: Sample-return 60-degree sphere-cone forebody, white backshell, orange chute cover.
#include <cmath>

#include "mesh_builder.h"
#include "model_builders.h"
#include "profiles.h"
#include "texture_painters.h"

namespace avt::assets {

namespace {

// Shared look of a capsule: materials, painted regions and the surfaces built from them.
struct CapsuleLook {
  Surface shield;  // heat shield tiles
  Surface body;    // backshell skin
  Surface hatch;   // concentric hatch / cover
  Surface plain;   // flat colour (Kd) on the white region
  Surface dark;    // dark metal on the white region
};

CapsuleLook paintLook(Model& model, Rng& rng, const Rgb& shieldRgb, const Rgb& skinRgb,
                      const Rgb& lineRgb, const Rgb& plainKd, int windows, double stretch) {
  CapsuleLook look;
  const int shield = model.addMaterial("heat_shield", Rgb(1, 1, 1), 0.05, 8);
  const int skin = model.addMaterial("backshell", Rgb(1, 1, 1), 0.35, 40);
  const int hatch = model.addMaterial("hatch", Rgb(1, 1, 1), 0.3, 30);
  const int plain = model.addMaterial("cover", plainKd, 0.2, 20);
  const int dark = model.addMaterial("dark_metal", Rgb(0.25, 0.25, 0.27), 0.4, 40);

  const Region shieldRegion = model.atlas.allocate(128, 64);
  paintHeatShield(model.atlas.view(shieldRegion), shieldRgb, 24, 5, rng);
  const Region skinRegion = model.atlas.allocate(128, 128);
  cv::Mat skinView = model.atlas.view(skinRegion);
  paintPanelGrid(skinView, skinRgb, lineRgb, 12, 4);
  paintMottle(skinView, rng, 0.06);
  if (windows > 0) {
    // Windows on one side only (two fifths of the circumference).
    paintWindows(skinView(cv::Rect(0, 0, 128 / 5 * 2, 128)), 0.55, windows, 0.08,
                 Rgb(0.05, 0.07, 0.12), stretch);
  }
  const Region hatchRegion = model.atlas.allocate(64, 64);
  paintConcentric(model.atlas.view(hatchRegion), skinRgb * 0.9, skinRgb * 0.55, 4);

  look.shield = {shield, shieldRegion.uv};
  look.body = {skin, skinRegion.uv};
  look.hatch = {hatch, hatchRegion.uv};
  look.plain = {plain, model.atlas.white().uv};
  look.dark = {dark, model.atlas.white().uv};
  return look;
}

// Spherical-section heat shield from its pole (lowest point) to a rounded shoulder, closed
// by a flat top disk that the backshell covers.
void heatShield(MeshBuilder& b, const CapsuleLook& look, double rim, double sag, double zPole,
                double shoulder, int segments) {
  const double sphere = (rim * rim + sag * sag) / (2.0 * sag);
  const double reach = std::asin(rim / sphere);
  std::vector<ProfilePoint> profile;
  appendArc(profile, 0.0, zPole + sphere, sphere, sphere, -0.5 * M_PI, -0.5 * M_PI + reach, 5,
            true);
  profile.push_back({rim + 0.3 * shoulder, zPole + sag + 0.5 * shoulder, true});
  profile.push_back({rim, zPole + sag + shoulder, false});
  b.lathe("heat_shield", profile, segments, {look.shield}, look.dark, frame({0, 0, 0}));
}

Model apolloLike(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const CapsuleLook look = paintLook(model, rng, Rgb(0.30, 0.22, 0.16), Rgb(0.78, 0.78, 0.80),
                                     Rgb(0.55, 0.55, 0.58), Rgb(0.7, 0.7, 0.7), 5, 3.0);
  MeshBuilder b(model.mesh);
  const int n = 32;
  // Heat shield: 1.95 m across, 0.2 m sag.
  heatShield(b, look, 0.97, 0.2, -0.8, 0.1, n);
  // Backshell cone (33 degrees) up to the docking tunnel, closed by the hatch.
  std::vector<ProfilePoint> body{
      {0.95, -0.5, false, 0}, {0.3, 0.5}, {0.22, 0.56, false, 1}, {0.22, 0.76}};
  b.lathe("backshell", body, n, {look.body, look.dark}, look.hatch, frame({0, 0, 0}));
  // Four RCS thruster quads on the cone, normal to its surface.
  const double slope = std::atan2(0.65, 1.0);  // cone face tilt from vertical, rad
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 4 + k * M_PI / 2;
    const Eigen::Vector3d radial(std::cos(a), std::sin(a), 0.0);
    const Eigen::Vector3d out =
        (radial * std::cos(slope) + Eigen::Vector3d::UnitZ() * std::sin(slope)).normalized();
    const Eigen::Vector3d at = radial * 0.7 + Eigen::Vector3d(0, 0, -0.12);
    b.box("rcs_quad", {0.14, 0.14, 0.12}, frame(at, out, Eigen::Vector3d::UnitZ()), look.dark);
  }
  return model;
}

Model soyuzLike(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const CapsuleLook look = paintLook(model, rng, Rgb(0.22, 0.20, 0.18), Rgb(0.45, 0.47, 0.40),
                                     Rgb(0.30, 0.32, 0.27), Rgb(0.35, 0.35, 0.33), 2, 3.7);
  MeshBuilder b(model.mesh);
  const int n = 32;
  // Shallow heat shield, 2.1 m across.
  heatShield(b, look, 1.05, 0.14, -0.92, 0.08, n);
  // "Headlight" bell: bulging sides narrowing to the hatch.
  std::vector<ProfilePoint> body{{1.04, -0.7, false, 0}};
  appendArc(body, 0.0, -0.7, 1.08, 1.55, 0.05, 1.05, 6);
  body.back().smooth = false;
  body.push_back({0.34, body.back().z, false, 1});
  body.push_back({0.34, body.back().z + 0.1});
  b.lathe("descent_module", body, n, {look.body, look.dark}, look.hatch, frame({0, 0, 0}));
  // Periscope fairing and the parachute container lid on the side.
  b.box("periscope", {0.16, 0.12, 0.2}, frame({0.0, 0.97, -0.05}, Eigen::Vector3d(0, 0.3, 1)),
        look.dark);
  b.frustum("chute_lid", 0.22, 0.2, 0.06, 16, look.plain, look.plain,
            frame({-0.93, 0.0, 0.1}, Eigen::Vector3d(-1, 0, 0.45)));
  return model;
}

Model sampleReturn(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const CapsuleLook look = paintLook(model, rng, Rgb(0.16, 0.12, 0.10), Rgb(0.88, 0.88, 0.86),
                                     Rgb(0.6, 0.6, 0.62), Rgb(0.9, 0.45, 0.12), 0, 1.0);
  MeshBuilder b(model.mesh);
  const int n = 32;
  // Forebody: a 60-degree sphere-cone heat shield, 2.0 m across, nose cap radius 0.4 m.
  std::vector<ProfilePoint> fore;
  const double cone = M_PI / 3;  // half-angle, rad
  appendArc(fore, 0.0, -0.55 + 0.4, 0.4, 0.4, -0.5 * M_PI, -0.5 * M_PI + (0.5 * M_PI - cone), 3,
            true);
  fore.push_back({0.96, fore.back().z + (0.96 - fore.back().r) / std::tan(cone), true});
  fore.push_back({1.0, fore.back().z + 0.04, true});
  fore.push_back({0.98, fore.back().z + 0.04, false});
  b.lathe("heat_shield", fore, n, {look.shield}, look.dark, frame({0, 0, 0}));
  // Backshell: a steep cone up to the parachute cover dome.
  const double zBase = fore.back().z;
  std::vector<ProfilePoint> back{
      {0.98, zBase, false, 0}, {0.45, zBase + 0.55, false}, {0.42, zBase + 0.55, false, 1}};
  appendArc(back, 0.0, zBase + 0.55, 0.42, 0.22, 0.0, 0.5 * M_PI, 4);
  b.lathe("backshell", back, n, {look.body, look.plain}, look.dark, frame({0, 0, 0}));
  // Recovery beacon antennas on the backshell.
  for (const double a : {0.3, 0.3 + M_PI}) {
    const Eigen::Vector3d at(0.62 * std::cos(a), 0.62 * std::sin(a), zBase + 0.4);
    b.frustum("beacon", 0.015, 0.015, 0.3, 6, look.dark, look.dark,
              frame(at, Eigen::Vector3d(std::cos(a), std::sin(a), 2.0)));
  }
  return model;
}

}  // namespace

Model buildCapsule(const std::string& name, int variant) {
  switch (variant) {
    case 1:
      return apolloLike(name);
    case 2:
      return soyuzLike(name);
    default:
      return sampleReturn(name);
  }
}

}  // namespace avt::assets
