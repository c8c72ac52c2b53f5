// The Earth and star background (engine/render/earth_background.h).
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "engine/io/mesh_loader.h"
#include "engine/io/target_library.h"
#include "engine/render/renderer.h"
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
  RenderTarget target(k.width_px, k.height_px);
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
  RenderTarget tiles(2 * k.width_px, k.height_px);
  const std::vector<DrawItem> left{{&satellite, pose({0, 0, 7}, {0, 0, 1}, 0.3), 1}};
  const std::vector<DrawItem> right{{&box, pose({0.2, 0.1, 6}, {1, 1, 0}, 2.0), 1}};
  renderer.draw_tiles(tiles, k, {TiledView{0, 0, &left, Lighting{}}, TiledView{k.width_px, 0, &right, side}});
  CameraImages both;
  tiles.read_back(k, both);
  hashes.push_back(images_hash(both));
  const std::vector<std::uint64_t> mains{0x29524905113ae558ull, 0xffcd03c6196e378dull, 0x87fd5777ae26a661ull};
  for (std::size_t i = 0; i < hashes.size(); ++i) EXPECT_EQ(hashes[i], mains[i]) << "render " << i;
}

}  // namespace
}  // namespace avt
