#include "engine/render/gpu_mesh.h"

#include <algorithm>
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/image/cv_image.h"

namespace avt {

namespace {

// Interleaved layout: position (3), normal (3), uv (2), colour (3), Ks and Ns (4).
struct Vertex {
  float position[3];
  float normal[3];
  float uv[2];
  float color[3];
  float specular[4];
};

}  // namespace

GpuMesh::GpuMesh(const MeshData& mesh)
    : vertex_array_(gl_generate(gl().GenVertexArrays)),
      vertices_(gl_generate(gl().GenBuffers)),
      indices_(gl_generate(gl().GenBuffers)),
      texture_(gl_generate(gl().GenTextures)),
      index_count_(static_cast<GLsizei>(mesh.indices.size())) {
  std::vector<Vertex> interleaved(mesh.positions.size());
  for (std::size_t i = 0; i < interleaved.size(); ++i) {
    Vertex& v = interleaved[i];
    for (int k = 0; k < 3; ++k) {
      v.position[k] = mesh.positions[i][k];
      v.normal[k] = mesh.normals[i][k];
      v.color[k] = mesh.colors[i][k];
    }
    // A mesh without specular data is matte (Ks = 0).
    for (int k = 0; k < 4; ++k) v.specular[k] = mesh.specular.empty() ? (k == 3 ? 1.0f : 0.0f) : mesh.specular[i][k];
    v.uv[0] = mesh.uvs[i][0];
    v.uv[1] = mesh.uvs[i][1];
  }
  gl().BindVertexArray(vertex_array_.get());
  gl().BindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  gl().BufferData(GL_ARRAY_BUFFER, interleaved.size() * sizeof(Vertex), interleaved.data(), GL_STATIC_DRAW);
  gl().BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  gl().BufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t), mesh.indices.data(),
               GL_STATIC_DRAW);
  // Attribute locations match the shader in renderer.cpp.
  const std::array<std::pair<int, std::size_t>, 5> attributes = {{
      {3, offsetof(Vertex, position)}, {3, offsetof(Vertex, normal)},
      {2, offsetof(Vertex, uv)}, {3, offsetof(Vertex, color)}, {4, offsetof(Vertex, specular)}}};
  for (GLuint location = 0; location < attributes.size(); ++location) {
    gl().EnableVertexAttribArray(location);
    gl().VertexAttribPointer(location, attributes[location].first, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(attributes[location].second));
  }
  gl().BindVertexArray(0);
  // The sphere about the box centre that holds every vertex.
  if (!mesh.positions.empty()) {
    Eigen::Vector3f lo = mesh.positions[0], hi = mesh.positions[0];
    for (const Eigen::Vector3f& p : mesh.positions) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    center_M_ = 0.5f * (lo + hi);
    for (const Eigen::Vector3f& p : mesh.positions) radius_m_ = std::max(radius_m_, double((p - center_M_).norm()));
  }

  // A mesh without texture samples a single white texel, so one shader serves all.
  gl().BindTexture(GL_TEXTURE_2D, texture_.get());
  gl().PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const unsigned char white[3] = {255, 255, 255};
  const bool textured = !mesh.texture.empty();
  cv::Mat flipped;
  if (textured) cv::flip(cv_view(mesh.texture), flipped, 0);  // image rows run top-down, GL's bottom-up
  gl().TexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, textured ? flipped.cols : 1, textured ? flipped.rows : 1, 0,
               GL_RGB, GL_UNSIGNED_BYTE, textured ? flipped.data : white);
  gl().GenerateMipmap(GL_TEXTURE_2D);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

void GpuMesh::draw_geometry() const {
  gl().BindVertexArray(vertex_array_.get());
  gl().DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

void GpuMesh::draw() const {
  gl().BindVertexArray(vertex_array_.get());
  gl().ActiveTexture(GL_TEXTURE0);
  gl().BindTexture(GL_TEXTURE_2D, texture_.get());
  gl().DrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

}  // namespace avt
