// Procedural texture patterns shared by the categories, painted into atlas regions.
//
// Every painter draws into a region view (CV_8UC3, BGR) with OpenCV primitives and the
// model's Rng only, so textures are deterministic. Colours are linear RGB in [0, 1].
// Detail lives here rather than in geometry: the triangle budget is tight.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "rng.h"

namespace avt::assets {

using Rgb = Eigen::Vector3d;  // linear RGB in [0, 1] (3)

// OpenCV colour (BGR, 0..255) of an RGB colour scaled by `gain`.
cv::Scalar bgr(const Rgb& rgb, double gain = 1.0);

// Solid colour.
void paintFlat(cv::Mat roi, const Rgb& colour);
// Adds blotchy low-frequency brightness variation of +-`amount` (0..1).
void paintMottle(cv::Mat roi, Rng& rng, double amount);

// Crinkled multi-layer insulation foil: facets of varying brightness and crease lines.
void paintFoil(cv::Mat roi, const Rgb& colour, Rng& rng);
// Solar array face: cols x rows cells with gaps, busbars and a frame.
void paintSolarCells(cv::Mat roi, int cols, int rows, const Rgb& cell, Rng& rng);
// Radiator face: white panel with parallel coolant tubes along t.
void paintRadiator(cv::Mat roi, const Rgb& colour, int tubes);
// Structural skin: `cols` x `rows` panel outlines on a base colour, with rivet rows.
void paintPanelGrid(cv::Mat roi, const Rgb& base, const Rgb& line, int cols, int rows);
// Horizontal band across the region between t0 and t1 (0 top, 1 bottom).
void paintBand(cv::Mat roi, double t0, double t1, const Rgb& colour);
// Roll-pattern band: `count` alternating blocks of a and b between t0 and t1.
void paintCheckerBand(cv::Mat roi, double t0, double t1, int count, const Rgb& a, const Rgb& b);
// Truss face: bays of frame members with a diagonal brace each, on a dark background.
void paintLattice(cv::Mat roi, int bays, const Rgb& member, const Rgb& background);
// Ablative heat shield: tiles in a cols x rows grid with charring.
void paintHeatShield(cv::Mat roi, const Rgb& colour, int cols, int rows, Rng& rng);
// Concentric rings from `outer` at the rim to `inner` at the centre (lens, nozzle exit).
void paintConcentric(cv::Mat roi, const Rgb& outer, const Rgb& inner, int rings);
// A row of `count` round windows centred on line t, of radius `radius` (fraction of height).
// `stretch` is how many times more metres a texel spans along s than along t on the part,
// so the windows come out round on the model.
void paintWindows(cv::Mat roi, double t, int count, double radius, const Rgb& glass,
                  double stretch = 1.0);

}  // namespace avt::assets
