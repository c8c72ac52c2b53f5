#pragma once
// Draws meshes seen from a pinhole camera (OpenCV frame: x right, y down, z forward) into a
// RenderTarget. Lighting is a directional sun plus a little ambient, over a black sky.
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/render/gl_context.h"
#include "engine/render/gl_object.h"
#include "engine/render/gpu_mesh.h"
#include "engine/render/intrinsics.h"
#include "engine/render/render_target.h"

namespace avt {

struct DrawItem {
  const GpuMesh* mesh = nullptr;
  Eigen::Isometry3d T_C_M = Eigen::Isometry3d::Identity();  // mesh frame M into camera C
  std::uint8_t id = 0;                                      // written to the mask (0 = sky)
};

struct Lighting {
  Eigen::Vector3d sun_direction_C{0.3, 0.5, 1.0};  // direction the light travels, in C
  double ambient = 0.12;                           // unitless share of unlit brightness
};

// OpenGL clip matrix for intrinsics K, mapping C directly (image row 0 at GL row 0).
Eigen::Matrix4f projection_from_intrinsics(const Intrinsics& k);

class Renderer {
 public:
  Renderer();  // owns its OSMesa context
  // Uploads once; the returned mesh lives as long as the renderer.
  const GpuMesh& upload(const MeshData& mesh);
  void draw(RenderTarget& target, const Intrinsics& k, const std::vector<DrawItem>& items,
            const Lighting& lighting);
  GlContext& context() { return context_; }

 private:
  GlContext context_;
  GlProgram program_;
  GLint mvp_location_ = -1;
  GLint normal_matrix_location_ = -1;
  GLint sun_location_ = -1;
  GLint ambient_location_ = -1;
  GLint id_location_ = -1;
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
};

}  // namespace avt
