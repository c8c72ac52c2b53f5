// The sun's map fit, in pure maths: the footprint covers what receives shadows and the depth
// range every caster, and the map's size keeps a texel within a camera pixel.
#include <gtest/gtest.h>

#include "engine/render/shadow_map.h"

namespace avt {
namespace {

// C's point p in the map's clip space.
Eigen::Vector3d clip(const Eigen::Matrix4d& light, const Eigen::Vector3d& p_C) {
  return (light * p_C.homogeneous()).head<3>();
}

// m across the map's square.
double footprint_m(const Eigen::Matrix4d& light) { return 2.0 / light.block(0, 0, 1, 3).norm(); }

TEST(ShadowFit, FootprintCoversTheReceiversOnlyAndDepthEveryCaster) {
  // The sun behind the camera (travelling along +z of C), a 1 m target at 5 m and the chaser's
  // 0.5 m box at the camera: the box is between the sun and the target.
  const Eigen::Vector3d sun_C(0, 0, 1);
  const std::vector<ShadowSphere> spheres = {{{0, 0, 5}, 1.0, true}, {{0, 0, 0}, 0.5, false}};
  const Eigen::Matrix4d light = sun_view_projection(sun_C, spheres);
  // Across the light the map spans the target's sphere (2 m, 1 % margin), not the box's.
  EXPECT_NEAR(footprint_m(light), 2.02, 1e-9);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(1, 0, 5), Eigen::Vector3d(0, -1, 5)})
    EXPECT_LE(clip(light, p).head<2>().cwiseAbs().maxCoeff(), 1.0);
  // Along it, the box's near face and the target's far side are both inside the depth range.
  EXPECT_GE(clip(light, {0, 0, -0.5}).z(), -1.0);
  EXPECT_LE(clip(light, {0, 0, 6}).z(), 1.0);
  EXPECT_LT(clip(light, {0, 0, -0.5}).z(), clip(light, {0, 0, 4}).z()) << "depth grows along the light";
}

TEST(ShadowFit, WithoutReceiversTheCastersSetTheFootprint) {
  const Eigen::Matrix4d light = sun_view_projection({1, 0, 0}, {{{0, 0, 5}, 2.0, false}});
  EXPECT_NEAR(footprint_m(light), 4.04, 1e-9);
}

TEST(ShadowFit, MapSizeKeepsATexelWithinACameraPixel) {
  const double fx_px = 221.7;  // the paper's 256 px, 60 deg camera
  // A 3 m footprint at 5 m: a pixel is 22.6 mm there, 256 texels give 11.7 mm.
  EXPECT_EQ(shadow_map_size_px(3.0, 5.0, fx_px), kShadowMapMinPx);
  // An 11 m wall at 8 m: 36 mm pixels need 306 texels, so 512.
  EXPECT_EQ(shadow_map_size_px(11.0, 8.0, fx_px), 512);
  // Close up, a pixel shrinks: 1 m away, 4.5 mm; 3 m need 666 texels, so 1024.
  EXPECT_EQ(shadow_map_size_px(3.0, 1.0, fx_px), 1024);
  // Never above the largest map, even with the camera inside the target.
  EXPECT_EQ(shadow_map_size_px(20.0, -1.0, fx_px), kShadowMapMaxPx);
  for (const double z_m : {1.0, 2.0, 5.0, 8.0}) {
    const int size = shadow_map_size_px(4.0, z_m, fx_px);
    if (size < kShadowMapMaxPx) {
      EXPECT_LE(4.0 / size, z_m / fx_px) << z_m;
    }
  }
}

}  // namespace
}  // namespace avt
