// User meshes in any format assimp reads become targets with the same physics.
#include "engine/io/mesh_loader.h"

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include "engine/io/input_error.h"
#include "engine/physics/mass_properties.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

// Re-exports the test box through assimp's own exporters, so each format is genuine.
std::filesystem::path export_box(const std::string& format, const std::string& extension) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(testing::testdata("box.obj"), aiProcess_Triangulate);
  EXPECT_NE(scene, nullptr);
  const std::filesystem::path out = std::filesystem::temp_directory_path() / ("avt_box_export." + extension);
  Assimp::Exporter exporter;
  EXPECT_EQ(exporter.Export(scene, format, out.string()), AI_SUCCESS) << exporter.GetErrorString();
  return out;
}

class MeshFormats : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(MeshFormats, LoadWithTheBoxVolumeCentreAndInertia) {
  const MeshData mesh = load_mesh(export_box(GetParam().first, GetParam().second), 1.0);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  const MassProperties m = compute_mass_properties(mesh, 100.0);
  EXPECT_NEAR(m.volume_m3, 1.0, 1e-5);
  EXPECT_NEAR((m.com_M - Eigen::Vector3d(0.1, -0.2, 0.3)).norm(), 0, 1e-5);
  EXPECT_NEAR(m.inertia_M(2, 2), 100.0 * 5.0 / 12, 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Assimp, MeshFormats,
                         ::testing::Values(std::make_pair("stl", "stl"), std::make_pair("stlb", "stl"),
                                           std::make_pair("ply", "ply"), std::make_pair("gltf2", "gltf"),
                                           std::make_pair("glb2", "glb"), std::make_pair("obj", "obj")));

TEST(MeshLoader, ScaleMultipliesVertices) {
  const MeshData mesh = load_mesh(testing::testdata("box.obj"), 3.0);
  Eigen::Vector3f lo = mesh.positions[0], hi = lo;
  for (const auto& p : mesh.positions) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.x() - lo.x(), 6.0, 1e-5);
}

TEST(MeshLoader, MissingOrCorruptMeshIsInputErrorNamingTheFile) {
  for (const std::string name : {"nonexistent.obj", "corrupt.stl", "corrupt.obj"}) {
    try {
      load_mesh(testing::testdata(name), 1.0, "$.targets[0].mesh_path");
      FAIL() << name << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(e.file().find(name), std::string::npos);
      EXPECT_EQ(e.field(), "$.targets[0].mesh_path");
    }
  }
}

}  // namespace
}  // namespace avt
