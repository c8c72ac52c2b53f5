#pragma once
// A mesh uploaded once: interleaved vertices, indices and its texture, drawn in one call.
#include "engine/io/mesh_data.h"
#include "engine/render/gl_object.h"

namespace avt {

class GpuMesh {
 public:
  explicit GpuMesh(const MeshData& mesh);  // needs a current GL context
  void draw() const;
  GLuint texture() const { return texture_.get(); }
  GLsizei index_count() const { return index_count_; }

 private:
  GlVertexArray vertex_array_;
  GlBuffer vertices_;
  GlBuffer indices_;
  GlTexture texture_;
  GLsizei index_count_ = 0;
};

}  // namespace avt
