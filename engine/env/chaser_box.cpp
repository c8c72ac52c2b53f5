#include "engine/env/chaser_box.h"

namespace avt {

MeshData box_mesh(const Eigen::Vector3d& size_m) {
  MeshData mesh;
  mesh.source = "chaser box";
  const Eigen::Vector3f half = (0.5 * size_m).cast<float>();
  // Each face: its outward axis and sign; four corners so that each face has its own normal.
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      Eigen::Vector3f n = Eigen::Vector3f::Zero();
      n[axis] = static_cast<float>(sign);
      const Eigen::Vector3f u = Eigen::Vector3f::Unit((axis + 1) % 3), v = Eigen::Vector3f::Unit((axis + 2) % 3);
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (const auto& c : corners) {
        mesh.positions.push_back((n + c[0] * u + c[1] * v).cwiseProduct(half));
        mesh.normals.push_back(n);
        mesh.uvs.emplace_back(0.0f, 0.0f);
        mesh.colors.emplace_back(1.0f, 1.0f, 1.0f);
      }
      // u x v = n, so (0, 1, 2) turns counter-clockwise seen from outside for sign +1.
      const std::uint32_t order[2][6] = {{0, 2, 1, 0, 3, 2}, {0, 1, 2, 0, 2, 3}};
      for (std::uint32_t i : order[sign > 0]) mesh.indices.push_back(base + i);
    }
  }
  return mesh;
}

}  // namespace avt
