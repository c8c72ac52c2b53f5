// Textures are found as exporters write their paths, and a missing or broken one is reported
// the way docs/scene-format.md says: a missing one is a warning, an undecodable one an error.
#include "engine/io/texture_path.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "engine/io/image_file.h"
#include "engine/io/input_error.h"
#include "engine/io/mesh_loader.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

class TexturePaths : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test process: ctest runs the tests of this fixture in parallel.
    dir_ = fs::temp_directory_path() /
           ("avt_texture_paths_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "Maps");
    write_image_rgb(image_from_cv<Image8u3>(cv::Mat(4, 4, CV_8UC3, cv::Scalar(200, 100, 50))), dir_ / "wal67ar_small.jpg");
    write_image_rgb(image_from_cv<Image8u3>(cv::Mat(2, 2, CV_8UC3, cv::Scalar(1, 2, 3))), dir_ / "Maps" / "Hull.png");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The test box with a material that names `map_kd` as written.
  fs::path box_with_texture(const std::string& map_kd) {
    fs::copy_file(testing::testdata("box.obj"), dir_ / "box.obj", fs::copy_options::overwrite_existing);
    std::ofstream(dir_ / "box.mtl") << "newmtl grey\nKd 0.8 0.7 0.6\nmap_Kd " << map_kd << "\n";
    return dir_ / "box.obj";
  }

  fs::path dir_;
};

TEST_F(TexturePaths, WindowsSeparatorsResolve) {
  EXPECT_EQ(resolve_texture_path(dir_, ".\\wal67ar_small.jpg"), dir_ / "wal67ar_small.jpg");
  EXPECT_EQ(resolve_texture_path(dir_, "Maps\\Hull.png"), dir_ / "Maps" / "Hull.png");
}

TEST_F(TexturePaths, CaseIsIgnoredComponentByComponent) {
  EXPECT_EQ(resolve_texture_path(dir_, "WAL67AR_SMALL.JPG"), dir_ / "wal67ar_small.jpg");
  EXPECT_EQ(resolve_texture_path(dir_, "maps/hull.PNG"), dir_ / "Maps" / "Hull.png");
}

TEST_F(TexturePaths, AnotherMachinesAbsolutePathFallsBackToTheFileName) {
  EXPECT_EQ(resolve_texture_path(dir_, "C:\\Users\\me\\export\\wal67ar_small.jpg"), dir_ / "wal67ar_small.jpg");
  EXPECT_EQ(resolve_texture_path(dir_, "/home/other/wal67ar_small.jpg"), dir_ / "wal67ar_small.jpg");
}

TEST_F(TexturePaths, NothingMatchingIsNullopt) {
  EXPECT_EQ(resolve_texture_path(dir_, "missing.png"), std::nullopt);
  EXPECT_EQ(resolve_texture_path(dir_, ""), std::nullopt);
  EXPECT_EQ(resolve_texture_path(dir_, "Maps"), std::nullopt);  // a folder is not a texture
}

TEST_F(TexturePaths, AWindowsExportLoadsWithItsTexture) {
  const MeshData mesh = load_mesh(box_with_texture(".\\wal67ar_small.jpg"), 1.0);
  ASSERT_EQ(mesh.texture.width_px(), 4);
  ASSERT_EQ(mesh.texture.height_px(), 4);
  EXPECT_TRUE(mesh.warnings.empty());
}

TEST_F(TexturePaths, AMissingTextureIsAWarningAndAFlatColour) {
  const MeshData mesh = load_mesh(box_with_texture("gone.png"), 1.0);
  EXPECT_TRUE(mesh.texture.empty());
  ASSERT_EQ(mesh.warnings.size(), 1u);
  EXPECT_NE(mesh.warnings[0].find("gone.png"), std::string::npos);
  EXPECT_NEAR(mesh.colors[0].x(), 0.8, 1e-6);  // the material's Kd
}

TEST_F(TexturePaths, ATextureThatCannotBeDecodedIsAnError) {
  std::ofstream(dir_ / "broken.png") << "not a png";
  try {
    load_mesh(box_with_texture("broken.png"), 1.0);
    FAIL() << "loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map_Kd");
    EXPECT_NE(e.reason().find("broken.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace avt
