// Self-check run on every model before it is written; the generator aborts on failure.
//
// The engine integrates volume and inertia over the triangles and culls back faces, so a
// part with a hole or a flipped face would silently corrupt physics and rendering.
#pragma once

#include "model.h"

namespace avt::assets {

struct Budget {
  int maxTriangles = 2000;  // triangles per model
  double minExtent = 1.5;   // m, smallest allowed largest bounding-box extent
  double maxExtent = 4.0;   // m, largest allowed largest bounding-box extent
};

// Signed volume enclosed by a shell, m^3; positive when the shell faces outwards.
double signedVolume(const Mesh& mesh, const Shell& shell);

// Throws std::runtime_error naming the model and part on the first violated rule:
// every shell closed (each edge used once in each direction), outward (volume > 0) and
// free of degenerate triangles; triangles within budget; size within range; materials
// and UVs valid; each vertex normal unit length and on the outer side of its triangle.
void checkModel(const Model& model, const Budget& budget);

}  // namespace avt::assets
