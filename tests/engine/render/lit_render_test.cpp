// The physical sky's shader against geometry: the sun turns the lit side, the highlight sits
// at the mirror point, and the shadow's edge falls where the occluder's projection along the
// sun says. Drawn by the Renderer directly (llvmpipe), with analytic meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/env/chaser_box.h"
#include "engine/render/renderer.h"

namespace avt {
namespace {

// A UV sphere of radius r about M's origin, fine enough that interpolated normals are exact to
// a fraction of a degree; every vertex carries Ks/Ns.
MeshData sphere_mesh(double radius_m, const Eigen::Vector3f& kd, const Eigen::Vector4f& ks_ns) {
  MeshData m;
  const int rings = 96, segments = 192;
  for (int i = 0; i <= rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    for (int j = 0; j <= segments; ++j) {
      const double phi = 2 * std::numbers::pi * j / segments;
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      m.positions.push_back(n * static_cast<float>(radius_m));
      m.normals.push_back(n);
      m.uvs.emplace_back(0.0f, 0.0f);
      m.colors.push_back(kd);
      m.specular.push_back(ks_ns);
    }
  }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const std::uint32_t a = i * (segments + 1) + j, b = a + segments + 1;
      // Counter-clockwise seen from outside (theta x phi is outward).
      for (std::uint32_t k : {a, b, a + 1, a + 1, b, b + 1}) m.indices.push_back(k);
    }
  return m;
}

Intrinsics camera_256() {
  CameraSpec c;
  c.far_m = 30;
  return Intrinsics::from_camera(c);
}

Lighting sun(const Eigen::Vector3d& travel_C, bool specular, bool shadows) {
  Lighting l;
  l.physical = true;
  l.sun_direction_C = travel_C.normalized();
  l.sun_scale = 0.8;  // no channel clips
  l.ambient = 0.0;
  l.specular = specular;
  l.shadows = shadows;
  return l;
}

double luminance(const CameraImages& im, int v, int u) {
  return im.rgb.at(v, u, 0) + im.rgb.at(v, u, 1) + im.rgb.at(v, u, 2);
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / std::numbers::pi;
}

TEST(LitRender, SunDirectionTurnsTheLitSide) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  const GpuMesh& ball = renderer.upload(sphere_mesh(1.0, {1, 1, 1}, {0, 0, 0, 1}));
  const Eigen::Vector3d centre_C(0, 0, 5);
  const std::vector<DrawItem> items = {{&ball, Eigen::Isometry3d(Eigen::Translation3d(centre_C)), 1}};
  for (const Eigen::Vector3d& travel : {Eigen::Vector3d(0.5, 0.3, 1), Eigen::Vector3d(-0.8, 0.2, 0.6),
                                       Eigen::Vector3d(0.2, -0.9, 0.5), Eigen::Vector3d(0, 0, 1),
                                       Eigen::Vector3d(0.6, 0.6, 0.5)}) {
    renderer.draw(target, k, items, sun(travel, false, true));
    CameraImages im;
    target.read_back(k, im);
    // The brightest 3 % of the sphere's pixels, their normals from the depth image.
    std::vector<std::pair<double, Eigen::Vector3d>> lit;
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u)
        if (im.mask.at(v, u) == 1)
          lit.push_back({luminance(im, v, u), (k.back_project(u + 0.5, v + 0.5, im.depth_m.at(v, u)) - centre_C).normalized()});
    ASSERT_GT(lit.size(), 1000u);
    std::sort(lit.begin(), lit.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    const std::size_t top = lit.size() * 3 / 100;
    for (std::size_t i = 0; i < top; ++i) mean += lit[i].second;
    EXPECT_LT(angle_deg(mean, -travel), 10.0) << "sun travelling along " << travel.transpose();
  }
}

// The Blinn-Phong peak: the point of the sphere whose normal halves the sun and the eye.
Eigen::Vector3d mirror_point_C(const Eigen::Vector3d& centre_C, double radius_m, const Eigen::Vector3d& to_sun) {
  Eigen::Vector3d p = centre_C - radius_m * centre_C.normalized();
  for (int i = 0; i < 50; ++i) p = centre_C + radius_m * (to_sun + (-p).normalized()).normalized();
  return p;
}

TEST(LitRender, SpecularHighlightSitsAtTheMirrorPoint) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  // Dark diffuse, a sharp bright lobe: the brightest pixel is the highlight's peak.
  const GpuMesh& ball = renderer.upload(sphere_mesh(1.0, {0.1f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f, 400}));
  const Eigen::Vector3d centre_C(0.3, -0.2, 5);
  const std::vector<DrawItem> items = {{&ball, Eigen::Isometry3d(Eigen::Translation3d(centre_C)), 1}};
  for (const Eigen::Vector3d& travel : {Eigen::Vector3d(0.4, 0.2, 1), Eigen::Vector3d(-0.7, 0.4, 0.8),
                                       Eigen::Vector3d(0.1, -0.6, 1)}) {
    renderer.draw(target, k, items, sun(travel, true, false));
    CameraImages im;
    target.read_back(k, im);
    double best = -1;
    Eigen::Vector2d best_px = Eigen::Vector2d::Zero();
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u)
        if (im.mask.at(v, u) == 1 && luminance(im, v, u) > best) {
          best = luminance(im, v, u);
          best_px = {u + 0.5, v + 0.5};
        }
    const Eigen::Vector2d expected = k.project(mirror_point_C(centre_C, 1.0, -travel.normalized()));
    EXPECT_LT((best_px - expected).norm(), 2.0) << "sun " << travel.transpose() << ": brightest " << best_px.transpose()
                                                << ", mirror point " << expected.transpose();
    EXPECT_GT(best, 3 * 0.8 * 0.9 * 255 * 0.9);  // the lobe's peak, not the diffuse
  }
}

// A 1 m plate (5 cm thick) 3 m in front of a wall, the sun travelling along +x and +z: the
// shadow's right edge on the wall is the plate's front right edge pushed along the sun.
TEST(LitRender, ShadowEdgeFallsOnTheAnalyticProjection) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  const double plate_z = 5, wall_z = 8, thickness = 0.05;
  const GpuMesh& plate = renderer.upload(box_mesh({1.0, 1.0, thickness}));
  const GpuMesh& wall = renderer.upload(box_mesh({8.0, 8.0, thickness}));
  const std::vector<DrawItem> items = {
      {&plate, Eigen::Isometry3d(Eigen::Translation3d(0, 0, plate_z)), 1},
      {&wall, Eigen::Isometry3d(Eigen::Translation3d(0, 0, wall_z + thickness / 2)), 2}};
  for (const double slope : {0.3, 0.5, 0.7}) {
    const Eigen::Vector3d travel(slope, 0, 1);
    renderer.draw(target, k, items, sun(travel, false, true));
    CameraImages im;
    target.read_back(k, im);
    // Along the row through the centre, right of the plate: shadowed, then lit wall.
    const int v = k.height_px / 2;
    const double lit_level = luminance(im, v, static_cast<int>(k.project({3.0, 0, wall_z}).x()));
    // A strip of lit wall may show between the plate and its shadow: find the shadow first.
    double shadow_level = lit_level;
    for (int u = k.width_px / 2; u < k.width_px; ++u)
      if (im.mask.at(v, u) == 2) shadow_level = std::min(shadow_level, luminance(im, v, u));
    bool in_shadow = false;
    int first_lit_u = -1;
    for (int u = k.width_px / 2; u < k.width_px && first_lit_u < 0; ++u) {
      if (im.mask.at(v, u) != 2) continue;
      const bool lit = luminance(im, v, u) > 0.5 * (shadow_level + lit_level);
      in_shadow |= !lit;
      if (in_shadow && lit) first_lit_u = u;
    }
    ASSERT_GE(first_lit_u, 0);
    EXPECT_LT(shadow_level, 0.1 * lit_level) << "the wall behind the plate is in shadow";
    // The plate's front right edge is the silhouette the sun sees last.
    const double front_z = plate_z - thickness / 2;
    const double edge_x = 0.5 + (wall_z - front_z) * slope;
    const double expected_u = k.project({edge_x, 0, wall_z}).x();
    EXPECT_NEAR(first_lit_u, expected_u, 2.0) << "slope " << slope;
    // No acne: the lit wall beyond the edge is one flat level.
    for (int u = first_lit_u + 3; u < k.width_px; ++u) {
      if (im.mask.at(v, u) != 2) continue;
      EXPECT_NEAR(luminance(im, v, u), lit_level, 3.0) << "u " << u;
    }
  }
}

// The sun straight behind the chaser: its box (which only casts, never drawn) throws a square
// shadow on a plate 5 m ahead, as large as the box, since the light is parallel.
TEST(LitRender, ChaserBoxShadowsTheTargetWhenTheSunIsBehindIt) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  const double plate_z = 5, box_half_m = 0.5;
  const GpuMesh& plate = renderer.upload(box_mesh({4.0, 4.0, 0.05}));
  const GpuMesh& box = renderer.upload(box_mesh({2 * box_half_m, 2 * box_half_m, 0.5}));
  const std::vector<DrawItem> items = {{&plate, Eigen::Isometry3d(Eigen::Translation3d(0, 0, plate_z)), 1}};
  Lighting light = sun({0, 0, 1}, false, true);
  light.shadow_caster = {&box, Eigen::Isometry3d::Identity(), 0};
  renderer.draw(target, k, items, light);
  CameraImages im;
  target.read_back(k, im);
  const int v = k.height_px / 2;
  const double lit_level = luminance(im, v, static_cast<int>(k.project({1.5, 0, plate_z - 0.025}).x()));
  EXPECT_LT(luminance(im, v, k.width_px / 2), 0.1 * lit_level) << "the plate's centre is in the box's shadow";
  int first_lit_u = -1;
  for (int u = k.width_px / 2; u < k.width_px && first_lit_u < 0; ++u)
    if (luminance(im, v, u) > 0.5 * lit_level) first_lit_u = u;
  EXPECT_NEAR(first_lit_u, k.project({box_half_m, 0, plate_z - 0.025}).x(), 2.0);
  // Without the caster the centre is lit.
  light.shadow_caster = {};
  renderer.draw(target, k, items, light);
  target.read_back(k, im);
  EXPECT_NEAR(luminance(im, v, k.width_px / 2), lit_level, 3.0);
}

// Without `physical`, specular data on the mesh changes nothing: the paper's shader ignores Ks.
TEST(LitRender, LegacyLightingIgnoresSpecular) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  const GpuMesh& matte = renderer.upload(sphere_mesh(1.0, {1, 1, 1}, {0, 0, 0, 1}));
  const GpuMesh& shiny = renderer.upload(sphere_mesh(1.0, {1, 1, 1}, {1, 1, 1, 50}));
  const Eigen::Isometry3d at(Eigen::Translation3d(0, 0, 5));
  CameraImages a, b;
  renderer.draw(target, k, {{&matte, at, 1}}, Lighting{});
  target.read_back(k, a);
  renderer.draw(target, k, {{&shiny, at, 1}}, Lighting{});
  target.read_back(k, b);
  for (int v = 0; v < k.height_px; ++v)
    for (int u = 0; u < k.width_px; ++u) ASSERT_EQ(luminance(a, v, u), luminance(b, v, u));
}

}  // namespace
}  // namespace avt
