// A user mesh imported in a child process gives the in-process loader's arrays, and every way
// the importer can fail on a malformed file becomes an InputError naming the file and reason.
#include "engine/io/isolated_mesh_import.h"

#include <gtest/gtest.h>

#include <cstdlib>

#include "engine/io/input_error.h"
#include "engine/io/mesh_loader.h"
#include "tests/engine/test_scenes.h"

#if defined(__SANITIZE_ADDRESS__)
#define AVT_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AVT_TEST_UNDER_ASAN 1
#endif
#endif

namespace avt {
namespace {

constexpr const char* kField = "$.targets[0].mesh_path";

std::string malformed(const std::string& name) { return testing::testdata("malformed/" + name); }

// The InputError an import raises, or a failure if it loads.
InputError import_error(const std::string& path, const MeshImportLimits& limits) {
  try {
    import_mesh_isolated(path, 1.0, kField, limits);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " imported";
  return InputError("", "", "");
}

TEST(IsolatedMeshImport, GivesTheInProcessLoadersArraysBitForBit) {
  const MeshData direct = load_mesh(testing::testdata("box.obj"), 2.5);
  const MeshData isolated = import_mesh_isolated(testing::testdata("box.obj"), 2.5, kField, {});
  ASSERT_EQ(isolated.positions.size(), direct.positions.size());
  for (std::size_t i = 0; i < direct.positions.size(); ++i) {
    EXPECT_EQ(isolated.positions[i], direct.positions[i]);
    EXPECT_EQ(isolated.normals[i], direct.normals[i]);
    EXPECT_EQ(isolated.uvs[i], direct.uvs[i]);
    EXPECT_EQ(isolated.colors[i], direct.colors[i]);
  }
  EXPECT_EQ(isolated.indices, direct.indices);
  EXPECT_EQ(isolated.source, direct.source);
}

TEST(IsolatedMeshImport, TheFilesOwnErrorsComeBackAsTheLoaderRaisesThem) {
  const InputError e = import_error(testing::testdata("corrupt.stl"), {});
  EXPECT_NE(e.file().find("corrupt.stl"), std::string::npos);
  EXPECT_EQ(e.field(), kField);
  EXPECT_NE(std::string(e.what()).find("corrupt or unsupported mesh"), std::string::npos) << e.what();
}

// A binary PLY whose data stops right after its header: assimp reads past the end (SIGSEGV).
TEST(IsolatedMeshImport, AnImporterCrashIsAnInputErrorNamingTheFile) {
  const InputError e = import_error(malformed("body_cut_after_header.ply"), {});
  EXPECT_NE(e.file().find("body_cut_after_header.ply"), std::string::npos);
  EXPECT_EQ(e.field(), kField);
  EXPECT_NE(e.reason().find("the importer crashed"), std::string::npos) << e.what();
}

// A PLY header cut off inside a property list: assimp loops on it.
TEST(IsolatedMeshImport, AnImporterThatLoopsIsStoppedAtTheTimeLimit) {
  MeshImportLimits limits;
  limits.time_s = 1;
  const InputError e = import_error(malformed("header_cut_mid_property_list.ply"), limits);
  EXPECT_NE(e.reason().find("the importer took over 1 s"), std::string::npos) << e.what();
}

// An OFF header that claims 3.5e11 vertices: the importer allocates for them.
TEST(IsolatedMeshImport, AnImporterThatEatsMemoryIsStoppedAtTheMemoryLimit) {
  MeshImportLimits limits;
  limits.memory_mb = 256;
  const InputError e = import_error(malformed("absurd_vertex_count.off"), limits);
  EXPECT_NE(e.file().find("absurd_vertex_count.off"), std::string::npos);
#ifndef AVT_TEST_UNDER_ASAN
  EXPECT_NE(e.reason().find("the importer needed over 256 MB"), std::string::npos) << e.what();
#else
  // ASan's allocator aborts on a failed allocation instead of throwing: a crash, still exit 2.
  EXPECT_NE(e.reason().find("the importer"), std::string::npos) << e.what();
#endif
}

// The child starts with the parent's pages resident (a training's replay buffer, say): only
// what it adds counts against the limit.
TEST(IsolatedMeshImport, AParentLargerThanTheLimitCanStillImport) {
  std::vector<char> resident(384u << 20, 1);  // 384 MB, touched, so resident in this process
  MeshImportLimits limits;
  limits.memory_mb = 256;
  const MeshData mesh = import_mesh_isolated(testing::testdata("box.obj"), 1.0, kField, limits);
  EXPECT_EQ(mesh.triangle_count(), 12u);
  EXPECT_EQ(resident[resident.size() / 2], 1);
}

TEST(IsolatedMeshImport, AReplyOverTheOutputLimitIsRefused) {
  MeshImportLimits limits;
  limits.output_mb = 1e-4;  // 105 bytes: less than the box's 24 vertices
  const InputError e = import_error(testing::testdata("box.obj"), limits);
  EXPECT_NE(e.reason().find("the mesh is over 0.0001 MB"), std::string::npos) << e.what();
}

TEST(IsolatedMeshImport, AMissingFileIsReportedWithoutAChild) {
  const InputError e = import_error(testing::testdata("nonexistent.obj"), {});
  EXPECT_EQ(e.reason(), "mesh file not found");
}

TEST(MeshImportLimits, EnvironmentVariablesOverrideTheScene) {
  MeshImportLimits scene;
  scene.memory_mb = 100;
  setenv("AVT_MESH_TIME_S", "2.5", 1);
  setenv("AVT_MESH_OUTPUT_MB", "7", 1);
  const MeshImportLimits limits = scene.with_environment();
  EXPECT_EQ(limits.memory_mb, 100);
  EXPECT_EQ(limits.time_s, 2.5);
  EXPECT_EQ(limits.output_mb, 7);
  setenv("AVT_MESH_MEMORY_MB", "-3", 1);
  EXPECT_THROW(scene.with_environment(), InputError);
  unsetenv("AVT_MESH_MEMORY_MB");
  unsetenv("AVT_MESH_TIME_S");
  unsetenv("AVT_MESH_OUTPUT_MB");
}

}  // namespace
}  // namespace avt
