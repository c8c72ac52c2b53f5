#pragma once
// The chaser as the shadow map sees it: its collision box (chaser.size_m), centred on B's origin.
#include <Eigen/Core>

#include "engine/io/mesh_data.h"

namespace avt {

// A closed box of edges size_m (m) along x, y, z of its frame, 12 outward counter-clockwise triangles.
MeshData box_mesh(const Eigen::Vector3d& size_m);

}  // namespace avt
