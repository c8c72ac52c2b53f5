// Rocket bodies: stages of revolution about +z, nose or payload adapter at +z, engines at -z.
//
// Each body is one lathe whose bands switch surface at stage joints (interstage, skirt,
// fairing), so the stack is a single closed part with no overlapping volume; nozzles are
// separate bells whose exit disk carries a dark concentric "hole" texture.
// 1: two-stage launcher, white with a roll-pattern band, ogive fairing, one engine.
// 2: spent upper stage, orange foam tank with domes, dark adapter, big nozzle, ACS pods.
// 3: grey three-section launcher, hammerhead fairing, four engines and four fins.
#include <cmath>

#include "mesh_builder.h"
#include "model_builders.h"
#include "profiles.h"
#include "texture_painters.h"

namespace avt::assets {

namespace {

struct RocketLook {
  Surface lower;   // first-stage skin
  Surface upper;   // second-stage skin
  Surface nose;    // fairing or adapter skin
  Surface joint;   // interstage / skirt metal
  Surface nozzle;  // nozzle outer wall
  Surface exit;    // nozzle exit disk (dark concentric)
  Surface base;    // flat base and small parts (Kd on the white region)
};

// Paints a stage skin: panels, a band or roll pattern, rivet seams.
void paintSkin(cv::Mat view, Rng& rng, const Rgb& base, const Rgb& accent, bool checker) {
  paintPanelGrid(view, base, base * 0.75, 8, 3);
  if (checker)
    paintCheckerBand(view, 0.08, 0.2, 8, accent, base);
  else
    paintBand(view, 0.1, 0.16, accent);
  paintMottle(view, rng, 0.05);
}

RocketLook paintLook(Model& model, Rng& rng, const Rgb& lowerRgb, const Rgb& upperRgb,
                     const Rgb& noseRgb, const Rgb& accent, bool checker) {
  const int skin = model.addMaterial("skin", Rgb(1, 1, 1), 0.3, 30);
  const int metal = model.addMaterial("metal", Rgb(1, 1, 1), 0.5, 50);
  const int engine = model.addMaterial("engine", Rgb(1, 1, 1), 0.6, 60);
  const int base = model.addMaterial("base", Rgb(0.3, 0.3, 0.32), 0.3, 30);

  const Region lower = model.atlas.allocate(96, 112);
  paintSkin(model.atlas.view(lower), rng, lowerRgb, accent, checker);
  const Region upper = model.atlas.allocate(96, 96);
  paintSkin(model.atlas.view(upper), rng, upperRgb, accent, false);
  const Region nose = model.atlas.allocate(96, 64);
  paintPanelGrid(model.atlas.view(nose), noseRgb, noseRgb * 0.8, 2, 1);
  const Region joint = model.atlas.allocate(64, 32);
  paintRadiator(model.atlas.view(joint), Rgb(0.35, 0.35, 0.37), 12);  // ribbed stringers
  const Region nozzle = model.atlas.allocate(64, 48);
  paintFlat(model.atlas.view(nozzle), Rgb(0.42, 0.40, 0.38));
  paintBand(model.atlas.view(nozzle), 0.0, 0.15, Rgb(0.6, 0.5, 0.35));  // heat-tinted lip
  paintMottle(model.atlas.view(nozzle), rng, 0.1);
  const Region exit = model.atlas.allocate(48, 48);
  paintConcentric(model.atlas.view(exit), Rgb(0.35, 0.33, 0.3), Rgb(0.02, 0.02, 0.02), 6);

  return {{skin, lower.uv},
          {skin, upper.uv},
          {skin, nose.uv},
          {metal, joint.uv},
          {engine, nozzle.uv},
          {engine, exit.uv},
          {base, model.atlas.white().uv}};
}

// A bell nozzle hanging below `at`: exit of radius exitR at length m below, throat near the top.
void nozzle(MeshBuilder& b, const RocketLook& look, const Eigen::Vector3d& at, double exitR,
            double length, int segments) {
  std::vector<ProfilePoint> p;
  appendBell(p, exitR, -length, 0.35 * exitR, -0.12 * length, 4);
  p.push_back({0.5 * exitR, 0.0, false});
  b.lathe("nozzle", p, segments, {look.nozzle}, look.exit, frame(at));
}

Model twoStage(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const RocketLook look = paintLook(model, rng, Rgb(0.92, 0.92, 0.9), Rgb(0.92, 0.92, 0.9),
                                    Rgb(0.95, 0.95, 0.95), Rgb(0.08, 0.08, 0.08), true);
  MeshBuilder b(model.mesh);
  const int n = 32;
  // Skirt, first stage, tapered interstage, second stage, tangent-ogive fairing.
  std::vector<ProfilePoint> body{{0.36, -1.5, false, 3},
                                 {0.33, -1.35, false, 0},
                                 {0.33, 0.1, false, 3},
                                 {0.27, 0.3, false, 1},
                                 {0.27, 1.05, false, 2}};
  const double radius = 0.27, length = 0.9;  // m, fairing base radius and length
  const double ogive = (length * length + radius * radius) / (2.0 * radius);  // m, arc radius
  appendArc(body, radius - ogive, 1.05, ogive, ogive, 0.0, std::asin(length / ogive), 5);
  body.back().r = 0.0;  // the pointed tip
  body.back().smooth = false;
  b.lathe("stack", body, n, {look.lower, look.upper, look.nose, look.joint}, look.base,
          frame({0, 0, 0}));
  nozzle(b, look, {0, 0, -1.5}, 0.3, 0.45, n);
  return model;
}

Model upperStage(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const RocketLook look = paintLook(model, rng, Rgb(0.80, 0.45, 0.18), Rgb(0.80, 0.45, 0.18),
                                    Rgb(0.3, 0.3, 0.32), Rgb(0.55, 0.3, 0.12), false);
  MeshBuilder b(model.mesh);
  const int n = 32;
  // Aft dome, foam-insulated tank, conical payload adapter with its interface ring on top.
  std::vector<ProfilePoint> body{{0.3, -1.3, false, 3}};
  appendArc(body, 0.0, -1.05, 0.7, 0.25, -0.5 * M_PI + 0.45, 0.0, 3);
  body.back() = {0.7, -1.05, false, 0};  // crease into the tank
  body.push_back({0.7, 1.0, false, 2});
  body.push_back({0.46, 1.45, false, 3});
  body.push_back({0.46, 1.55});
  b.lathe("stage", body, n, {look.lower, look.upper, look.nose, look.joint}, look.base,
          frame({0, 0, 0}));
  nozzle(b, look, {0, 0, -1.3}, 0.42, 0.75, n);
  // Attitude-control thruster pods on opposite sides of the aft skirt.
  for (const double side : {1.0, -1.0}) {
    b.box("acs_pod", {0.14, 0.2, 0.25}, frame({side * 0.74, 0, -0.8}), look.base);
  }
  return model;
}

Model fourEngine(const std::string& name) {
  Rng rng(name);
  Model model(name, 256, 256);
  const RocketLook look = paintLook(model, rng, Rgb(0.72, 0.74, 0.76), Rgb(0.85, 0.85, 0.86),
                                    Rgb(0.9, 0.9, 0.92), Rgb(0.6, 0.1, 0.1), true);
  MeshBuilder b(model.mesh);
  const int n = 24;
  // Stage one, a ribbed interstage band, stage two, and a wider "hammerhead" fairing.
  std::vector<ProfilePoint> body{{0.4, -1.45, false, 0}, {0.4, 0.15, false, 3},
                                 {0.4, 0.35, false, 1},  {0.4, 1.0, false, 3},
                                 {0.47, 1.12, false, 2}, {0.47, 1.5, false}};
  appendArc(body, 0.0, 1.5, 0.47, 0.5, 0.0, 0.5 * M_PI, 5);
  b.lathe("stack", body, n, {look.lower, look.upper, look.nose, look.joint}, look.base,
          frame({0, 0, 0}));
  // Four engines in a square, and four fins between them.
  for (int k = 0; k < 4; ++k) {
    const double a = M_PI / 4 + k * M_PI / 2;
    nozzle(b, look, {0.2 * std::cos(a), 0.2 * std::sin(a), -1.45}, 0.14, 0.35, 16);
    const double f = k * M_PI / 2;
    const Eigen::Vector3d radial(std::cos(f), std::sin(f), 0);
    b.panel("fin", {0.34, 0.5, 0.04},
            frame(radial * 0.56 + Eigen::Vector3d(0, 0, -1.15),
                  radial.cross(Eigen::Vector3d::UnitZ()), radial),
            look.nose, look.nose, look.base);
  }
  return model;
}

}  // namespace

Model buildRocket(const std::string& name, int variant) {
  switch (variant) {
    case 1:
      return twoStage(name);
    case 2:
      return upperStage(name);
    default:
      return fourEngine(name);
  }
}

}  // namespace avt::assets
