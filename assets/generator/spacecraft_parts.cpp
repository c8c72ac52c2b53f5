#include "spacecraft_parts.h"

namespace avt::assets {

WingLook makeWingLook(Model& model, Rng& rng, int cols, int rows, const Rgb& cell) {
  const int cells = model.addMaterial("solar_cells", Rgb(1, 1, 1), 0.5, 80);
  const int back = model.addMaterial("panel_back", Rgb(0.82, 0.82, 0.80), 0.1, 10);
  const int metal = model.addMaterial("wing_frame", Rgb(0.6, 0.6, 0.62), 0.4, 40);
  const Region region = model.atlas.allocate(128, 96);
  paintSolarCells(model.atlas.view(region), cols, rows, cell, rng);
  return {{cells, region.uv}, {back, model.atlas.white().uv}, {metal, model.atlas.white().uv}};
}

double solarWing(MeshBuilder& b, const WingLook& look, const Eigen::Vector3d& root,
                 const Eigen::Vector3d& along, const Eigen::Vector3d& facing,
                 const WingShape& shape) {
  const Eigen::Vector3d u = along.normalized();
  // Yoke: a square rod from the root to the first panel's edge.
  if (shape.yoke > 0.0) {
    b.box("yoke", {shape.yoke, 0.04, 0.04}, frame(root + 0.5 * shape.yoke * u, facing, u),
          look.frame);
  }
  // Panels: cells on the local +z face (= facing), length along local x (= along).
  double reach = shape.yoke;
  for (int k = 0; k < shape.panels; ++k) {
    const Eigen::Vector3d centre = root + (reach + 0.5 * shape.panelLength) * u;
    b.panel("solar_panel", {shape.panelLength, shape.panelWidth, shape.thickness},
            frame(centre, facing, u), look.cells, look.back, look.frame);
    reach += shape.panelLength + (k + 1 < shape.panels ? shape.gap : 0.0);
  }
  return reach;
}

void dishAntenna(MeshBuilder& b, const Surface& front, const Surface& back, const Surface& feed,
                 const Eigen::Vector3d& at, const Eigen::Vector3d& boresight, double radius,
                 double depth, int segments) {
  // Closed reflector: convex back from the vertex to the rim, a thin lip, then the concave
  // front back to the axis. Both faces are paraboloids z = depth (r / radius)^2.
  const double lip = 0.02;  // m, reflector thickness
  const int steps = 3;
  std::vector<ProfilePoint> p;
  for (int i = 0; i <= steps; ++i) {
    const double r = radius * i / steps;
    p.push_back({r, depth * (r / radius) * (r / radius), i < steps, i == 0 ? 0 : -1});
  }
  for (int i = steps; i >= 0; --i) {
    const double r = radius * i / steps;
    p.push_back({r, lip + depth * (r / radius) * (r / radius), i < steps, i == steps ? 1 : -1});
  }
  b.lathe("dish", p, segments, {back, front}, back, frame(at, boresight));
  // Feed: a rod on the axis ending in a small horn at the focus.
  const Eigen::Vector3d axis = boresight.normalized();
  const double focus = radius * radius / (4.0 * depth);
  rod(b, "feed_strut", feed, at + lip * axis, at + 0.9 * focus * axis, 0.015, 6);
  b.frustum("feed_horn", 0.02, 0.05, 0.08, 8, feed, feed,
            frame(at + (0.9 * focus + 0.04) * axis, -axis));
}

void rod(MeshBuilder& b, const std::string& label, const Surface& surface,
         const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int segments) {
  b.frustum(label, radius, radius, (to - from).norm(), segments, surface, surface,
            frame(0.5 * (from + to), to - from));
}

}  // namespace avt::assets
