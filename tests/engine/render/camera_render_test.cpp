// The rendered mask and depth agree with the mesh projected through the intrinsics.
#include <gtest/gtest.h>

#include "engine/env/environment.h"
#include "engine/io/mesh_loader.h"
#include "engine/io/target_library.h"
#include "engine/physics/mass_properties.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

// Half extents of tests/testdata/box.obj.
const Eigen::Vector3d kHalf(1.0, 0.5, 0.25);

struct Pose {
  Eigen::Vector3d p_C_T_m;
  Eigen::Vector3d attitude_deg;
};

class CameraRender : public ::testing::TestWithParam<Pose> {};

TEST_P(CameraRender, MaskBoxMatchesProjectedVertices) {
  Environment env(testing::box_scene(GetParam().p_C_T_m, GetParam().attitude_deg));
  const StepResult& r = env.reset(0);
  const Intrinsics& k = env.world()->intrinsics();
  // The silhouette of a convex box is the hull of its projected corners.
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner_T((i & 1 ? 1 : -1) * kHalf.x(), (i & 2 ? 1 : -1) * kHalf.y(), (i & 4 ? 1 : -1) * kHalf.z());
    const Eigen::Vector2d uv = k.project(r.info.p_C_T_m + r.info.q_C_T * corner_T);
    lo = lo.cwiseMin(uv);
    hi = hi.cwiseMax(uv);
  }
  const PixelRect box = r.info.bbox;
  EXPECT_NEAR(box.x, lo.x(), 1.0);
  EXPECT_NEAR(box.y, lo.y(), 1.0);
  EXPECT_NEAR(box.x + box.width, hi.x(), 1.0);
  EXPECT_NEAR(box.y + box.height, hi.y(), 1.0);
}

TEST_P(CameraRender, DepthBackProjectsOntoTheMeshSurface) {
  Environment env(testing::box_scene(GetParam().p_C_T_m, GetParam().attitude_deg));
  const StepResult& r = env.reset(0);
  const Intrinsics& k = env.world()->intrinsics();
  const Eigen::Matrix3d R_T_C = r.info.q_C_T.conjugate().toRotationMatrix();
  int target_pixels = 0;
  double worst_m = 0;
  for (int v = 0; v < r.observation.depth_m.height_px(); ++v) {
    for (int u = 0; u < r.observation.depth_m.width_px(); ++u) {
      const float z = r.observation.depth_m.at(v, u);
      const bool on_target = r.info.mask.at(v, u) == 1;
      ASSERT_EQ(on_target, z > 0) << "mask and depth disagree at " << u << "," << v;
      if (!on_target) continue;
      ++target_pixels;
      // Pixel centres are at (u + 0.5, v + 0.5) in the Eq. 4 convention.
      const Eigen::Vector3d p_T = R_T_C * (k.back_project(u + 0.5, v + 0.5, z) - r.info.p_C_T_m);
      // Distance from the box surface: the largest normalised coordinate should be 1.
      const double outside = (p_T.cwiseAbs() - kHalf).maxCoeff();
      worst_m = std::max(worst_m, std::abs(outside));
    }
  }
  EXPECT_GT(target_pixels, 200);
  EXPECT_LT(worst_m, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Poses, CameraRender,
                         ::testing::Values(Pose{{0, 0, 5}, {0, 0, 0}}, Pose{{0.6, -0.4, 6}, {20, 35, -15}},
                                           Pose{{-1.0, 0.8, 9}, {-40, 10, 70}}));

// Every library model: the silhouette's extremes are mesh vertices, so the mask's bounding box
// equals the box of all vertices projected through the intrinsics.
TEST(CameraRender, LibraryMasksMatchProjectedVertices) {
  for (const LibraryEntry& entry : TargetLibrary::shipped().entries()) {
    SceneSpec scene = testing::box_scene({0.3, -0.2, 6}, {25, -40, 60});
    scene.targets[0].mesh_path.clear();
    scene.targets[0].model = entry.name;
    Environment env(scene);
    const StepResult& r = env.reset(0);
    const MeshData mesh = load_mesh(entry.file, 1.0);
    const Eigen::Vector3d com_M = compute_mass_properties(mesh, 1.0).com_M;
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const Eigen::Vector3f& p_M : mesh.positions) {
      const Eigen::Vector2d uv = env.world()->intrinsics().project(r.info.p_C_T_m + r.info.q_C_T * (p_M.cast<double>() - com_M));
      lo = lo.cwiseMin(uv);
      hi = hi.cwiseMax(uv);
    }
    const PixelRect box = r.info.bbox;
    EXPECT_NEAR(box.x, lo.x(), 1.0) << entry.name;
    EXPECT_NEAR(box.y, lo.y(), 1.0) << entry.name;
    EXPECT_NEAR(box.x + box.width, hi.x(), 1.0) << entry.name;
    EXPECT_NEAR(box.y + box.height, hi.y(), 1.0) << entry.name;
  }
}

TEST(CameraRender, NothingBeyondTheFarClip) {
  Environment env(testing::box_scene({0, 0, 25}));
  const StepResult& r = env.reset(0);
  EXPECT_EQ(cv::countNonZero(cv_view(r.observation.depth_m)), 0);
  EXPECT_EQ(cv::countNonZero(cv_view(r.info.mask)), 0);
  EXPECT_FALSE(r.info.in_view);
}

TEST(CameraRender, SunLightsTheTargetOverBlackSky) {
  Environment env(testing::box_scene({0, 0, 5}, {10, 20, 0}));
  const StepResult& r = env.reset(0);
  const cv::Scalar sky = cv::mean(cv_view(r.observation.rgb), cv_view(r.info.mask) == 0);
  const cv::Scalar target = cv::mean(cv_view(r.observation.rgb), cv_view(r.info.mask) == 1);
  EXPECT_EQ(sky[0] + sky[1] + sky[2], 0);
  EXPECT_GT(target[0], 60);
}

}  // namespace
}  // namespace avt
