// The child-to-parent mesh encoding round-trips, and its decoder refuses anything inconsistent.
#include "engine/io/mesh_wire.h"

#include <gtest/gtest.h>

#include "engine/io/mesh_loader.h"
#include "tests/engine/test_scenes.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

MeshData textured_box() {
  MeshData mesh = load_mesh(testing::testdata("box.obj"), 1.0);
  mesh.texture = image_from_cv<Image8u3>(cv::Mat(3, 5, CV_8UC3, cv::Scalar(10, 20, 30)));
  mesh.warnings = {"one", "two"};
  return mesh;
}

TEST(MeshWire, RoundTripsEveryArrayTheTextureAndTheWarnings) {
  const MeshData mesh = textured_box();
  const std::optional<MeshImportReply> reply = decode_mesh_reply(encode_mesh(mesh));
  ASSERT_TRUE(reply && reply->mesh);
  const MeshData& back = *reply->mesh;
  EXPECT_EQ(back.positions, mesh.positions);
  EXPECT_EQ(back.normals, mesh.normals);
  EXPECT_EQ(back.uvs, mesh.uvs);
  EXPECT_EQ(back.colors, mesh.colors);
  EXPECT_EQ(back.indices, mesh.indices);
  EXPECT_EQ(back.warnings, mesh.warnings);
  ASSERT_EQ(back.texture.width_px(), 5);
  ASSERT_EQ(back.texture.height_px(), 3);
  EXPECT_EQ(cv::norm(cv_view(back.texture), cv_view(mesh.texture), cv::NORM_INF), 0);
}

TEST(MeshWire, RoundTripsAnError) {
  const std::optional<MeshImportReply> reply = decode_mesh_reply(encode_import_error("a.obj", "map_Kd", "bad"));
  ASSERT_TRUE(reply);
  EXPECT_FALSE(reply->mesh);
  EXPECT_EQ(reply->error_file, "a.obj");
  EXPECT_EQ(reply->error_field, "map_Kd");
  EXPECT_EQ(reply->error_reason, "bad");
}

TEST(MeshWire, EveryTruncationIsRefused) {
  const std::string bytes = encode_mesh(textured_box());
  for (std::size_t n = 0; n < bytes.size(); n += 7) EXPECT_FALSE(decode_mesh_reply(bytes.substr(0, n))) << n;
  EXPECT_FALSE(decode_mesh_reply(bytes + "x"));
}

TEST(MeshWire, AnIndexPastTheVerticesIsRefused) {
  MeshData mesh = textured_box();
  mesh.indices.back() = static_cast<std::uint32_t>(mesh.positions.size());
  EXPECT_FALSE(decode_mesh_reply(encode_mesh(mesh)));
}

}  // namespace
}  // namespace avt
