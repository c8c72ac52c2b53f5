#include "engine/physics/mass_properties.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace avt {

namespace {

// Solid-box inertia about its centre, for meshes that enclose no volume.
MassProperties box_properties(const MeshData& mesh, double mass_kg) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  for (const Eigen::Vector3f& p : mesh.positions) {
    lo = lo.cwiseMin(p.cast<double>());
    hi = hi.cwiseMax(p.cast<double>());
  }
  const Eigen::Vector3d e = (hi - lo).cwiseMax(1e-3);
  MassProperties m;
  m.mass_kg = mass_kg;
  m.volume_m3 = e.prod();
  m.com_M = (lo + hi) / 2;
  m.inertia_M = Eigen::Vector3d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(),
                                e.x() * e.x() + e.y() * e.y())
                    .asDiagonal();
  m.inertia_M *= mass_kg / 12.0;
  return m;
}

}  // namespace

MassProperties compute_mass_properties(const MeshData& mesh, double mass_kg) {
  // Signed volume, first and second moments of the tetrahedra (origin, a, b, c).
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // integral of x x^T over the volume
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    const double v = a.dot(b.cross(c)) / 6.0;
    volume += v;
    first += v * (a + b + c) / 4.0;
    // Exact covariance of a tetrahedron with one vertex at the origin.
    const Eigen::Vector3d s = a + b + c;
    second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties m;
  if (std::abs(volume) < 1e-9) {
    m = box_properties(mesh, mass_kg);
  } else {
    // Inverted winding gives a negative volume with the same shape: flip the sign.
    const double sign = volume < 0 ? -1.0 : 1.0;
    volume *= sign;
    first *= sign;
    second *= sign;
    const double density = mass_kg / volume;
    m.mass_kg = mass_kg;
    m.volume_m3 = volume;
    m.com_M = first / volume;
    // Covariance about the COM, then I = tr(C) 1 - C.
    const Eigen::Matrix3d covariance =
        density * (second - volume * m.com_M * m.com_M.transpose());
    m.inertia_M = covariance.trace() * Eigen::Matrix3d::Identity() - covariance;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m.inertia_M);
  m.R_M_P = solver.eigenvectors();
  if (m.R_M_P.determinant() < 0) m.R_M_P.col(2) *= -1;
  m.principal_kgm2 = solver.eigenvalues().cwiseMax(1e-9);
  return m;
}

}  // namespace avt
