// Without a `lighting` block a scene renders exactly as before issue 29 (Lambert + ambient 0.12,
// the fixed sun): the camera's RGB, depth and mask of every library target hash to the values
// main's renderer produced, committed in tests/testdata/legacy_image_hashes.txt.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "engine/env/environment.h"
#include "engine/io/target_library.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

// FNV-1a over raw bytes: any changed pixel changes the hash.
std::uint64_t fnv1a(const void* data, std::size_t bytes, std::uint64_t hash) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
  return hash;
}

// Row by row, so row padding never enters the hash.
template <class T, int Channels>
std::uint64_t image_hash(const Image<T, Channels>& image, std::uint64_t hash) {
  for (int y = 0; y < image.height_px(); ++y)
    hash = fnv1a(image.row(y), std::size_t(image.width_px()) * Channels * sizeof(T), hash);
  return hash;
}

std::uint64_t frame_hash(const StepResult& r) {
  std::uint64_t h = 14695981039346656037ull;
  h = image_hash(r.observation.rgb, h);
  h = image_hash(r.observation.depth_m, h);
  return image_hash(r.info.mask, h);
}

std::map<std::string, std::string> committed_hashes() {
  std::ifstream file(testing::testdata("legacy_image_hashes.txt"));
  std::map<std::string, std::string> hashes;
  for (std::string line; std::getline(file, line);) {
    if (line.empty() || line[0] == '#') continue;  // comments
    std::istringstream fields(line);
    std::string name, hash;
    if (fields >> name >> hash) hashes[name] = hash;
  }
  return hashes;
}

// Two poses per target (front and turned), so faces at many angles to the sun are in the hash.
TEST(LegacyLighting, LibraryImagesWithoutLightingBlockAreBitIdenticalToMain) {
  const auto expected = committed_hashes();
  const Eigen::Vector3d attitudes_deg[2] = {{0, 0, 0}, {25, -40, 60}};
  for (const LibraryEntry& entry : TargetLibrary::shipped().entries()) {
    for (int pose = 0; pose < 2; ++pose) {
      SceneSpec scene = testing::box_scene({0.3, -0.2, 6}, attitudes_deg[pose]);
      scene.targets[0].mesh_path.clear();
      scene.targets[0].model = entry.name;
      Environment env(scene);
      std::ostringstream hash;
      hash << std::hex << frame_hash(env.reset(0));
      const std::string key = entry.name + "/" + std::to_string(pose);
      const auto it = expected.find(key);
      if (it == expected.end())
        ADD_FAILURE() << "no committed hash; this build gives: " << key << " " << hash.str();
      else
        EXPECT_EQ(hash.str(), it->second) << key;
    }
  }
  EXPECT_EQ(expected.size(), 2 * TargetLibrary::shipped().entries().size());
}

}  // namespace
}  // namespace avt
