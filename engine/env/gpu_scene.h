#pragma once
// Engine-internal: the GL side of a CompiledWorld. One context, the shader, and the meshes
// uploaded once, shared by every environment of that world.
#include <Eigen/Geometry>
#include <vector>

#include "engine/render/renderer.h"

namespace avt {

struct GpuScene {
  Renderer renderer;                           // owns the OSMesa context and the meshes
  std::vector<const GpuMesh*> target_meshes;   // per target, in the renderer
  std::vector<Eigen::Isometry3d> T_T_M;        // mesh frame M in the target frame T (COM offset)
  const GpuMesh* chaser_mesh = nullptr;        // null when the asset is missing
  const GpuMesh* chaser_box = nullptr;         // chaser.size_m box centred on B, shadow caster (lit scenes)
};

}  // namespace avt
