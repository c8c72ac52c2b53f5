#include "engine/io/target_library.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "engine/io/mesh_loader.h"

namespace avt {
namespace {

// Measured on these machines: ~1.8k triangles render at ~1200 fps at 256x256 (DESIGN.md).
constexpr int kTriangleBudget = 2000;

TEST(TargetLibrary, HasEighteenModelsInFiveCategoriesWithThePaperSplit) {
  const TargetLibrary& library = TargetLibrary::shipped();
  ASSERT_EQ(library.entries().size(), 18u);
  std::map<std::string, int> per_category;
  for (const LibraryEntry& e : library.entries()) ++per_category[e.category];
  EXPECT_EQ(per_category, (std::map<std::string, int>{
                              {"asteroid", 6}, {"capsule", 3}, {"rocket", 3}, {"satellite", 3}, {"station", 3}}));
  std::set<std::string> held_out;
  for (const LibraryEntry& e : library.split("eval")) held_out.insert(e.name);
  EXPECT_EQ(held_out, (std::set<std::string>{"asteroid_05", "asteroid_06", "capsule_03", "rocket_03",
                                             "satellite_03", "station_03"}));
  EXPECT_EQ(library.split("train").size(), 12u);
}

TEST(TargetLibrary, EveryModelLoadsThroughAssimpWithinTheTriangleBudget) {
  for (const LibraryEntry& e : TargetLibrary::shipped().entries()) {
    const MeshData mesh = load_mesh(e.file, 1.0);
    EXPECT_EQ(static_cast<int>(mesh.triangle_count()), e.triangles) << e.name;
    EXPECT_LE(mesh.triangle_count(), static_cast<std::size_t>(kTriangleBudget)) << e.name;
    EXPECT_FALSE(mesh.texture.empty()) << e.name << " has no texture";
    Eigen::Vector3f lo = mesh.positions[0], hi = lo;
    for (const auto& p : mesh.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double size = (hi - lo).maxCoeff();
    EXPECT_NEAR(size, e.size_m, 0.01) << e.name;
    EXPECT_GE(size, 1.4) << e.name;
    EXPECT_LE(size, 4.1) << e.name;
  }
}

TEST(TargetLibrary, UnknownNameIsNotFound) {
  EXPECT_EQ(TargetLibrary::shipped().find("asteroid_99"), nullptr);
  EXPECT_NE(TargetLibrary::shipped().find("station_03"), nullptr);
}

}  // namespace
}  // namespace avt
