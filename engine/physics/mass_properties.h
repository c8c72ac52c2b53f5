#pragma once
// Mass, centre of mass and principal inertia of a closed triangle mesh at uniform density.
// Bullet's btConvexTriangleMeshShape::calculatePrincipalAxisTransform takes |volume| of each
// tetrahedron, which is only right for convex meshes; our stations and satellites are not,
// so this sums signed tetrahedra (divergence theorem) and diagonalises with Eigen.
#include <Eigen/Core>

#include "engine/io/mesh_data.h"

namespace avt {

struct MassProperties {
  double mass_kg = 0;                  // kg
  double volume_m3 = 0;                // m^3, enclosed volume
  Eigen::Vector3d com_M;               // m, centre of mass in the mesh frame M
  Eigen::Matrix3d inertia_M;           // kg m^2, about the COM, in M axes
  Eigen::Matrix3d R_M_P;               // principal axes P expressed in M (right-handed)
  Eigen::Vector3d principal_kgm2;      // kg m^2, diagonal inertia in P
};

// Falls back to the bounding box's solid inertia when the mesh encloses no volume (open
// or inconsistently wound surfaces), so user meshes of any quality still simulate.
MassProperties compute_mass_properties(const MeshData& mesh, double mass_kg);

}  // namespace avt
