#pragma once
// A mesh uploaded once: interleaved vertices, indices and its texture, drawn in one call.
#include <Eigen/Core>

#include "engine/io/mesh_data.h"
#include "engine/render/gl_object.h"

namespace avt {

class GpuMesh {
 public:
  explicit GpuMesh(const MeshData& mesh);  // needs a current GL context
  void draw() const;
  // The triangles only (no texture bound): the shadow map's depth pass.
  void draw_geometry() const;
  // The bounding sphere of the vertices, in M: the shadow map fits its view to it.
  const Eigen::Vector3f& center_M() const { return center_M_; }
  double radius_m() const { return radius_m_; }
  GLuint texture() const { return texture_.get(); }
  GLsizei index_count() const { return index_count_; }

 private:
  GlVertexArray vertex_array_;
  GlBuffer vertices_;
  GlBuffer indices_;
  GlTexture texture_;
  GLsizei index_count_ = 0;
  Eigen::Vector3f center_M_ = Eigen::Vector3f::Zero();
  double radius_m_ = 0;
};

}  // namespace avt
