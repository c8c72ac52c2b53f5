// Parts shared by satellites, stations and the chaser: solar wings, dishes and rods.
#pragma once

#include "mesh_builder.h"
#include "rng.h"
#include "texture_painters.h"

namespace avt::assets {

// Surfaces of a solar wing: cell face, substrate back and metal frame/yoke.
struct WingLook {
  Surface cells;
  Surface back;
  Surface frame;
};

// Adds the wing materials ("solar_cells", "panel_back", "wing_frame") and paints a cell
// grid of cols x rows cells (along x rows across) for one panel.
WingLook makeWingLook(Model& model, Rng& rng, int cols, int rows, const Rgb& cell);

// Dimensions of a solar wing.
struct WingShape {
  int panels = 2;            // panels in a row
  double panelLength = 0.6;  // m, along the wing
  double panelWidth = 0.8;   // m, across the wing
  double thickness = 0.03;   // m
  double gap = 0.02;         // m, between panels
  double yoke = 0.2;         // m, rod from the root to the first panel
};

// A wing rooted at `root`, stretching along `along`, cells facing `facing` (orthogonal to
// `along`): a yoke rod, then the panels. Returns the tip distance from the root, m.
double solarWing(MeshBuilder& b, const WingLook& look, const Eigen::Vector3d& root,
                 const Eigen::Vector3d& along, const Eigen::Vector3d& facing,
                 const WingShape& shape);

// Parabolic dish antenna of rim `radius` and `depth` (m) whose vertex sits at `at` and whose
// concave side looks along `boresight`, with a feed rod on the axis.
void dishAntenna(MeshBuilder& b, const Surface& front, const Surface& back, const Surface& feed,
                 const Eigen::Vector3d& at, const Eigen::Vector3d& boresight, double radius,
                 double depth, int segments);

// Thin cylinder (rod antenna, boom, strut) from `from` to `to`.
void rod(MeshBuilder& b, const std::string& label, const Surface& surface,
         const Eigen::Vector3d& from, const Eigen::Vector3d& to, double radius, int segments);

}  // namespace avt::assets
