// The Earth and star background (engine/render/earth_background.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/image/cv_image.h"
#include "engine/io/image_file.h"
#include "engine/io/input_error.h"
#include "engine/io/mesh_loader.h"
#include "engine/io/target_library.h"
#include "engine/render/renderer.h"
#include "engine/render/star_field.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

// 64-bit FNV-1a over raw bytes.
std::uint64_t fnv1a(const void* data, std::size_t size, std::uint64_t hash = 1469598103934665603ull) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  return hash;
}

template <class T, int N>
std::uint64_t image_hash(const Image<T, N>& image, std::uint64_t hash) {
  for (int y = 0; y < image.height_px(); ++y) hash = fnv1a(image.row(y), std::size_t(image.width_px()) * N * sizeof(T), hash);
  return hash;
}

std::uint64_t images_hash(const CameraImages& images) {
  return image_hash(images.depth_m, image_hash(images.mask, image_hash(images.rgb, 1469598103934665603ull)));
}

Intrinsics camera_256() {
  CameraSpec camera;
  return Intrinsics::from_camera(camera);
}

Eigen::Isometry3d pose(const Eigen::Vector3d& p_C_M_m, const Eigen::Vector3d& axis, double angle_rad) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(p_C_M_m);
  T.rotate(Eigen::AngleAxisd(angle_rad, axis.normalized()));
  return T;
}

CameraImages render(Renderer& renderer, const Intrinsics& k, const std::vector<DrawItem>& items, const Lighting& lighting) {
  renderer.context().make_current();  // the target belongs to this renderer's context
  RenderTarget target(renderer.context(), k.width_px, k.height_px);
  renderer.draw(target, k, items, lighting);
  CameraImages images;
  target.read_back(k, images);
  return images;
}

// Renders made with main's renderer before the background existed hashed to these (EGL on
// llvmpipe, the default backend; OSMesa gives the same): a scene without a visible Earth or stars must keep them.
TEST(EarthBackground, HiddenBackgroundKeepsMainsImages) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  const GpuMesh& box = renderer.upload(load_mesh(testing::testdata("box.obj"), 1.0));
  const GpuMesh& satellite = renderer.upload(load_mesh(TargetLibrary::shipped().entries().at(12).file, 1.0));
  std::vector<std::uint64_t> hashes;
  hashes.push_back(images_hash(render(renderer, k, {{&box, pose({0, 0, 5}, {1, 2, 3}, 0.7), 1}}, Lighting{})));
  Lighting side;
  side.sun_direction_C = {1.0, -0.2, 0.1};
  side.ambient = 0.05;
  hashes.push_back(images_hash(render(renderer, k, {{&box, pose({0.5, -0.3, 4}, {0, 1, 0}, 0.4), 1},
                                                    {&satellite, pose({-0.8, 0.4, 9}, {1, 0, 1}, 1.1), 2}}, side)));
  // Two tiles of one target, as the batch renderer draws them.
  RenderTarget tiles(renderer.context(), 2 * k.width_px, k.height_px);
  const std::vector<DrawItem> left{{&satellite, pose({0, 0, 7}, {0, 0, 1}, 0.3), 1}};
  const std::vector<DrawItem> right{{&box, pose({0.2, 0.1, 6}, {1, 1, 0}, 2.0), 1}};
  renderer.draw_tiles(tiles, k, {TiledView{0, 0, &left, Lighting{}}, TiledView{k.width_px, 0, &right, side}});
  CameraImages both;
  tiles.read_back(k, both);
  hashes.push_back(images_hash(both));
  const std::vector<std::uint64_t> mains{0x29524905113ae558ull, 0xffcd03c6196e378dull, 0x87fd5777ae26a661ull};
  for (std::size_t i = 0; i < hashes.size(); ++i) EXPECT_EQ(hashes[i], mains[i]) << "render " << i;
}

// Unit vector at `angle_deg` from the optical axis, in the x-z plane (towards +x).
Eigen::Vector3d off_axis(double angle_deg) {
  const double a = angle_deg * M_PI / 180.0;
  return {std::sin(a), 0.0, std::cos(a)};
}

// The Earth at altitude h in direction nadir_C, lit from behind the camera (so its limb is in
// daylight), no stars.
Lighting earth_lighting(const Eigen::Vector3d& nadir_C, double altitude_m) {
  Lighting lighting;
  lighting.earth.visible = true;
  lighting.earth.nadir_C = nadir_C.normalized();
  lighting.earth.altitude_m = altitude_m;
  lighting.sun_direction_C = nadir_C.normalized();
  return lighting;
}

// Whether the pixel's centre ray meets the sphere: its angle to the nadir is below asin(R/(R+h)).
bool analytic_on_earth(const Intrinsics& k, int u, int v, const Lighting& lighting) {
  const Eigen::Vector3d ray_C = k.back_project(u + 0.5, v + 0.5, 1.0).normalized();
  return std::acos(std::clamp(ray_C.dot(lighting.earth.nadir_C), -1.0, 1.0)) < earth_angular_radius_rad(lighting.earth.altitude_m);
}

int grey_sum(const CameraImages& images, int u, int v) {
  return images.rgb.at(v, u, 0) + images.rgb.at(v, u, 1) + images.rgb.at(v, u, 2);
}

struct LimbCase {
  double off_axis_deg;  // deg, the nadir's angle from the optical axis (towards +x)
  double altitude_m;    // m
  // Summed RGB that only the disc exceeds. The glow one pixel beyond the limb is at most
  // 0.3 exp(-height / 25 km) (x 3 x 255 x its colour's mean 0.63): up to about 100 in low
  // orbits, where a pixel spans some 10-25 km at the limb, nothing at GEO (190 km). The lit
  // disc at its edge is above 200 in low orbits (its rim's air), above 100 at GEO.
  int disc_threshold;
};

class EarthLimb : public ::testing::TestWithParam<LimbCase> {};

// Along rows across the image, the disc's first pixel on its left limb is within 1 px of
// where the analytic angular radius, projected through the intrinsics, puts it. The sun
// travels along +x, so it lights that limb.
TEST_P(EarthLimb, AngularRadiusMatchesAsinWithinOnePixel) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  Lighting lighting = earth_lighting(off_axis(GetParam().off_axis_deg), GetParam().altitude_m);
  lighting.sun_direction_C = Eigen::Vector3d::UnitX();
  const CameraImages images = render(renderer, k, {}, lighting);
  int rows_with_limb = 0;
  for (int v = 8; v < k.height_px; v += 24) {
    int first_rendered = -1, first_analytic = -1;
    for (int u = 0; u < k.width_px; ++u) {
      if (first_rendered < 0 && grey_sum(images, u, v) > GetParam().disc_threshold) first_rendered = u;
      if (first_analytic < 0 && analytic_on_earth(k, u, v, lighting)) first_analytic = u;
    }
    ASSERT_EQ(first_rendered < 0, first_analytic < 0) << "row " << v;
    if (first_analytic < 0) continue;
    // A limb inside the image (not the image's own edge) is what the row measures, seen from
    // space: the first bright pixel from the left, the lit side (deep in the disc, oceans are
    // darker, and the right limb is in the dark at high orbits).
    if (first_analytic > 0) {
      ++rows_with_limb;
      EXPECT_LE(std::abs(first_rendered - first_analytic), 1) << "row " << v;
    }
  }
  EXPECT_GE(rows_with_limb, 3);
}

INSTANTIATE_TEST_SUITE_P(Orbits, EarthLimb,
                         ::testing::Values(LimbCase{80, 500e3, 180}, LimbCase{75, 400e3, 180},
                                           LimbCase{50, 2000e3, 180}, LimbCase{5, 35786e3, 60}));

// The disc's pixels whose surface faces the sun (mu = N . -sun > 0.25) are bright, those
// facing away (mu < -0.25) dark, for a sun from the side and one oblique.
TEST(EarthBackground, DaySideFacesTheSun) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  const double altitude_m = 20000e3;  // the whole disc (14 deg across) in view
  for (const Eigen::Vector3d& sun_C : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0.5, -1, 0.3)}) {
    Lighting lighting = earth_lighting({0, 0, 1}, altitude_m);
    lighting.sun_direction_C = sun_C;
    const CameraImages images = render(renderer, k, {}, lighting);
    const double r = kEarthRadiusM / (kEarthRadiusM + altitude_m);  // in units of the distance to the centre
    double day_sum = 0, night_sum = 0;
    int day = 0, night = 0;
    for (int v = 0; v < k.height_px; ++v)
      for (int u = 0; u < k.width_px; ++u) {
        const Eigen::Vector3d d = k.back_project(u + 0.5, v + 0.5, 1.0).normalized();
        const double b = d.z(), miss2 = 1 - b * b;
        if (miss2 >= r * r) continue;
        const Eigen::Vector3d normal = ((b - std::sqrt(r * r - miss2)) * d - Eigen::Vector3d::UnitZ()).normalized();
        const double mu = normal.dot(-sun_C.normalized());
        if (mu > 0.25) day_sum += grey_sum(images, u, v), ++day;
        if (mu < -0.25) night_sum += grey_sum(images, u, v), ++night;
      }
    ASSERT_GT(day, 500);
    ASSERT_GT(night, 500);
    EXPECT_GT(day_sum / day, 100) << sun_C.transpose();
    EXPECT_LT(night_sum / night, 6) << sun_C.transpose();
  }
}

// The background writes no object id and no depth: mask 0 and depth 0 ("no return") on the
// Earth, its glow and the stars.
TEST(EarthBackground, MaskAndDepthStayEmpty) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  Lighting lighting = earth_lighting(off_axis(60), 500e3);
  lighting.earth.stars = true;
  const CameraImages images = render(renderer, k, {}, lighting);
  EXPECT_GT(cv::countNonZero(cv_view(images.rgb).reshape(1)), 10000);
  EXPECT_EQ(cv::countNonZero(cv_view(images.mask)), 0);
  EXPECT_EQ(cv::countNonZero(cv_view(images.depth_m)), 0);
}

// A target in front of the background: its pixels (colour, mask, depth) are those of a black
// sky's render, whatever is behind.
TEST(EarthBackground, TargetPixelsUnchangedByTheBackground) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  const GpuMesh& satellite = renderer.upload(load_mesh(TargetLibrary::shipped().entries().at(12).file, 1.0));
  const std::vector<DrawItem> items{{&satellite, pose({0.9, 0.2, 6}, {1, 0, 1}, 0.8), 1}};
  Lighting sky;
  sky.sun_direction_C = off_axis(75);
  Lighting behind = sky;
  behind.earth = earth_lighting(off_axis(75), 500e3).earth;
  behind.earth.stars = true;
  const CameraImages alone = render(renderer, k, items, sky);
  const CameraImages backed = render(renderer, k, items, behind);
  const cv::Mat target = cv_view(alone.mask) == 1;
  ASSERT_GT(cv::countNonZero(target), 1000);
  EXPECT_EQ(cv::norm(cv_view(alone.mask), cv_view(backed.mask), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(cv_view(alone.depth_m), cv_view(backed.depth_m), cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(cv_view(alone.rgb), cv_view(backed.rgb), cv::NORM_INF, target), 0);
  // And the background is there around it.
  EXPECT_GT(cv::mean(cv_view(backed.rgb), ~target)[2], 40);
}

// The Earth's disc hides the stars: inside it (1 px from the limb) the images with and
// without stars agree; beyond it, stars appear.
TEST(EarthBackground, EarthHidesTheStars) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  Lighting earth = earth_lighting(off_axis(70), 500e3);
  Lighting starry = earth;
  starry.earth.stars = true;
  starry.earth.star_brightness = 1.0;
  const CameraImages without = render(renderer, k, {}, earth), with = render(renderer, k, {}, starry);
  int inside = 0, stars_outside = 0;
  for (int v = 1; v < k.height_px - 1; ++v)
    for (int u = 1; u < k.width_px - 1; ++u) {
      bool deep = true;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) deep = deep && analytic_on_earth(k, u + du, v + dv, earth);
      if (deep) {
        ++inside;
        ASSERT_EQ(grey_sum(with, u, v), grey_sum(without, u, v)) << u << "," << v;
      } else if (grey_sum(with, u, v) > grey_sum(without, u, v) + 30) {
        ++stars_outside;
      }
    }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(stars_outside, 10);
}

// The stars are fixed in I: each lit pixel of a stars-only render is where a catalogue star
// projects through R_C_I and the intrinsics, and nearly every star in view lights one.
TEST(EarthBackground, StarsSitWhereTheCatalogueProjects) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  Lighting lighting;
  lighting.earth.stars = true;
  lighting.earth.star_brightness = 1.0;
  lighting.earth.R_C_I = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const CameraImages images = render(renderer, k, {}, lighting);
  cv::Mat expected = cv::Mat::zeros(k.height_px, k.width_px, CV_8U);
  int in_view = 0;
  for (const Star& star : star_catalogue()) {
    const Eigen::Vector3d d_C = lighting.earth.R_C_I * star.direction_I.cast<double>();
    if (d_C.z() <= 0) continue;
    const Eigen::Vector2d uv = k.project(d_C);
    if (uv.x() < 0 || uv.y() < 0 || uv.x() >= k.width_px || uv.y() >= k.height_px) continue;
    ++in_view;
    cv::circle(expected, cv::Point(int(uv.x()), int(uv.y())), 1, 255, cv::FILLED);  // within 1 px
  }
  cv::Mat red;
  cv::extractChannel(cv_view(images.rgb), red, 0);
  const cv::Mat lit = red > 0;
  const int lit_count = cv::countNonZero(lit);
  EXPECT_GT(in_view, 150);
  EXPECT_EQ(cv::countNonZero(lit & ~expected), 0);   // no star where none projects
  EXPECT_GE(lit_count, in_view * 95 / 100);          // nearly every one drawn (a few share pixels)
  EXPECT_LE(lit_count, in_view);
}

// A tile's background stays in its tile: a batch with the Earth in one view and a black sky
// in the other.
TEST(EarthBackground, TilesKeepTheirOwnBackground) {
  Renderer renderer;
  const Intrinsics k = camera_256();
  const std::vector<DrawItem> none;
  RenderTarget tiles(renderer.context(), 2 * k.width_px, k.height_px);
  renderer.draw_tiles(tiles, k, {TiledView{0, 0, &none, Lighting{}}, TiledView{k.width_px, 0, &none, earth_lighting(off_axis(60), 500e3)}});
  CameraImages both;
  tiles.read_back(k, both);
  const cv::Mat rgb = cv_view(both.rgb);
  EXPECT_EQ(cv::countNonZero(rgb(cv::Rect(0, 0, k.width_px, k.height_px)).reshape(1)), 0);
  const CameraImages single = render(renderer, k, none, earth_lighting(off_axis(60), 500e3));
  EXPECT_EQ(cv::norm(rgb(cv::Rect(k.width_px, 0, k.width_px, k.height_px)), cv_view(single.rgb), cv::NORM_INF), 0);
}

// Two renderers (two GL contexts) draw the same background bit for bit, and a renderer
// draws it the same every frame.
TEST(EarthBackground, DeterministicAcrossRenderers) {
  const Intrinsics k = camera_256();
  Lighting lighting = earth_lighting(off_axis(65), 600e3);
  lighting.sun_direction_C = {0.6, 0.3, 0.2};
  lighting.earth.R_C_E = Eigen::AngleAxisd(1.3, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  lighting.earth.stars = true;
  Renderer first, second;
  const std::uint64_t a = images_hash(render(first, k, {}, lighting));
  EXPECT_EQ(a, images_hash(render(second, k, {}, lighting)));
  EXPECT_EQ(a, images_hash(render(first, k, {}, lighting)));
}

// The background is drawn once and then copied while its inputs stay the same: a changed sun
// or view must draw it anew, and every copy must equal what a fresh renderer draws.
TEST(EarthBackground, CachedBackgroundFollowsEveryChangeOfItsInputs) {
  const Intrinsics k = camera_256();
  Lighting first = earth_lighting(off_axis(60), 500e3);
  first.earth.stars = true;
  Lighting sun_moved = first;
  sun_moved.sun_direction_C = Eigen::Vector3d(-0.7, 0.2, 0.3).normalized();
  Lighting view_moved = first;
  view_moved.earth.nadir_C = off_axis(40);
  Renderer cached;
  for (const Lighting* lighting : {&first, &first, &sun_moved, &view_moved, &first}) {
    Renderer fresh;
    EXPECT_EQ(images_hash(render(cached, k, {}, *lighting)), images_hash(render(fresh, k, {}, *lighting)));
  }
  EXPECT_NE(images_hash(render(cached, k, {}, first)), images_hash(render(cached, k, {}, sun_moved)));
}

TEST(EarthBackground, MissingTextureIsAnInputErrorNamingTheFile) {
  const std::filesystem::path empty = std::filesystem::temp_directory_path() / "avt_no_earth_assets";
  std::filesystem::create_directories(empty);
  setenv("AVT_ASSET_DIR", empty.c_str(), 1);
  Renderer renderer;
  try {
    render(renderer, camera_256(), {}, earth_lighting({0, 0, 1}, 500e3));
    ADD_FAILURE() << "no error without the texture";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("earth.png"), std::string::npos) << e.what();
  }
  unsetenv("AVT_ASSET_DIR");
}

TEST(EarthBackground, AngularRadiusFormula) {
  EXPECT_NEAR(earth_angular_radius_rad(500e3) * 180 / M_PI, 68.0, 0.05);  // the 136 deg disc
  EXPECT_NEAR(earth_angular_radius_rad(35786e3) * 180 / M_PI, 8.70, 0.01);
}

// A preview for people: a satellite lit from behind and above against the day-side Earth,
// with stars, written to the
// build folder (docs/earth-background.png is a copy).
TEST(EarthBackground, WritesAPreview) {
  Renderer renderer;
  CameraSpec camera;
  camera.width_px = camera.height_px = 512;
  const Intrinsics k = Intrinsics::from_camera(camera);
  const GpuMesh& satellite = renderer.upload(load_mesh(TargetLibrary::shipped().entries().at(13).file, 1.0));
  Lighting lighting;
  lighting.sun_direction_C = Eigen::Vector3d(-0.3, 0.9, -0.35).normalized();  // down onto the Earth, towards us
  lighting.earth.visible = true;
  lighting.earth.nadir_C = Eigen::Vector3d(0.2, 1.0, 0.9).normalized();
  lighting.earth.altitude_m = 500e3;
  lighting.earth.R_C_E = Eigen::AngleAxisd(2.0, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  lighting.earth.stars = true;
  const CameraImages images = render(renderer, k, {{&satellite, pose({0, -0.3, 7}, {1, 1, 0}, 0.9), 1}}, lighting);
  const std::filesystem::path out = std::filesystem::path(AVT_BINARY_DIR) / "earth_background_preview.png";
  write_image_rgb(images.rgb, out);
  EXPECT_TRUE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace avt
