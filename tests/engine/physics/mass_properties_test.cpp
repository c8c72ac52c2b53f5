#include "engine/physics/mass_properties.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "engine/io/mesh_loader.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

TEST(MassProperties, BoxMatchesAnalyticInertia) {
  const MeshData box = load_mesh(testing::testdata("box.obj"), 1.0);
  const MassProperties m = compute_mass_properties(box, 100.0);
  EXPECT_NEAR(m.volume_m3, 1.0, 1e-6);
  EXPECT_NEAR((m.com_M - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 0, 1e-6);
  // Solid cuboid a x b x c: I_xx = m (b^2 + c^2) / 12, and so on.
  EXPECT_NEAR(m.inertia_M(0, 0), 100.0 * (1.0 + 0.25) / 12, 1e-4);
  EXPECT_NEAR(m.inertia_M(1, 1), 100.0 * (4.0 + 0.25) / 12, 1e-4);
  EXPECT_NEAR(m.inertia_M(2, 2), 100.0 * (4.0 + 1.0) / 12, 1e-4);
  EXPECT_NEAR(m.inertia_M(0, 1), 0, 1e-6);
  EXPECT_NEAR(m.R_M_P.determinant(), 1.0, 1e-9);
}

TEST(MassProperties, ScaleChangesVolumeAndInertiaAsExpected) {
  const MeshData box = load_mesh(testing::testdata("box.obj"), 2.0);
  const MassProperties m = compute_mass_properties(box, 100.0);
  EXPECT_NEAR(m.volume_m3, 8.0, 1e-5);
  EXPECT_NEAR(m.inertia_M(0, 0), 4 * 100.0 * (1.0 + 0.25) / 12, 1e-3);
}

TEST(MassProperties, InvertedWindingGivesTheSameBody) {
  MeshData box = load_mesh(testing::testdata("box.obj"), 1.0);
  for (std::size_t t = 0; t < box.indices.size(); t += 3) std::swap(box.indices[t + 1], box.indices[t + 2]);
  const MassProperties m = compute_mass_properties(box, 100.0);
  EXPECT_NEAR(m.volume_m3, 1.0, 1e-6);
  EXPECT_NEAR(m.inertia_M(2, 2), 100.0 * 5.0 / 12, 1e-4);
}

}  // namespace
}  // namespace avt
