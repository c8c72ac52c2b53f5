#pragma once
// Draws meshes seen from a pinhole camera (OpenCV frame: x right, y down, z forward) into a
// RenderTarget. Lighting is a directional sun plus a little ambient, over a black sky or, when
// Lighting::earth asks, the Earth and the stars (engine/render/earth_background.h); a
// physical Lighting (a scene's `lighting` block) adds specular, the sun's shadow map and the
// Earth's albedo light in a second shader, leaving the first one untouched.
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/io/mesh_data.h"
#include "engine/render/earth_background.h"
#include "engine/render/gl_context.h"
#include "engine/render/intrinsics.h"
#include "engine/render/render_target.h"

namespace avt {

class GpuMesh;     // engine/render/gpu_mesh.h, engine-internal (GL)
class LitProgram;  // engine/render/lit_program.h, engine-internal (GL)
class ShadowMap;   // engine/render/shadow_map.h, engine-internal (GL)
struct ShadowCaster {
  const GpuMesh* mesh = nullptr;
  Eigen::Isometry3d T_C_M = Eigen::Isometry3d::Identity();  // mesh frame M into C
  bool receives = true;  // drawn in the image too (a target), not only casting (the chaser's box)
};
struct DrawItem {
  const GpuMesh* mesh = nullptr;
  Eigen::Isometry3d T_C_M = Eigen::Isometry3d::Identity();  // mesh frame M into camera C
  std::uint8_t id = 0;                                      // written to the mask (0 = sky)
};

struct Lighting {
  Eigen::Vector3d sun_direction_C{0.3, 0.5, 1.0};  // direction the light travels, in C
  double ambient = 0.12;                           // unitless share of unlit brightness
  EarthView earth;                                 // the Earth and stars behind the targets (off)
  // The rest is read only when `physical` (a scene with a `lighting` block): without it the
  // paper's Lambert + ambient shader draws, and no shadow pass runs.
  bool physical = false;
  double sun_scale = 1.0;                          // unitless: irradiance x eclipse factor
  bool specular = true;                            // Blinn-Phong from the meshes' Ks/Ns
  bool shadows = true;                             // the sun's shadow map
  Eigen::Vector3d albedo_direction_C{0.0, -1.0, 0.0};  // direction the Earth's reflected light travels, in C
  Eigen::Vector3d albedo_rgb = Eigen::Vector3d::Zero();  // unitless per channel: the Earth light's strength
  DrawItem shadow_caster;                          // casts a shadow, never drawn (the chaser's box); mesh null: none
};

// One camera view of a batch: its tile of the target and what it sees, lit in its own C.
struct TiledView {
  int x_px = 0;                                  // px, the tile's left edge in the target
  int y_px = 0;                                  // px, the tile's top row in the target
  const std::vector<DrawItem>* items = nullptr;  // not owned
  Lighting lighting;
};

// OpenGL clip matrix for intrinsics K, mapping C directly (image row 0 at GL row 0).
Eigen::Matrix4f projection_from_intrinsics(const Intrinsics& k);

class Renderer {
 public:
  Renderer();  // owns its GL context (EGL or OSMesa)
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;
  // Uploads once; the returned mesh lives as long as the renderer.
  const GpuMesh& upload(const MeshData& mesh);
  void draw(RenderTarget& target, const Intrinsics& k, const std::vector<DrawItem>& items,
            const Lighting& lighting);
  // Several cameras of the same intrinsics into tiles of one target, cleared once (the batch
  // renderer: one target, one read-back for N environments).
  void draw_tiles(RenderTarget& target, const Intrinsics& k, const std::vector<TiledView>& views);
  GlContext& context() { return context_; }
  // Frames drawn so far (draw and draw_tiles calls): tests count renders with it.
  std::uint64_t draw_count() const { return draw_count_; }

 private:
  void begin_frame(RenderTarget& target);  // binds and clears the whole target
  // The sun's shadow map of a view: the matrix from C to its texture, and the texture (0: no
  // shadow this frame).
  struct ShadowPass {
    Eigen::Matrix4f C_to_shadow = Eigen::Matrix4f::Identity();
    unsigned int texture = 0;  // GL texture name
  };
  // Draws the map when the lighting asks for one (GL: leaves the shadow framebuffer bound).
  ShadowPass shadow_pass(const std::vector<DrawItem>& items, const Lighting& lighting, double fx_px);
  void draw_items(const Intrinsics& k, const std::vector<DrawItem>& items, const Lighting& lighting,
                  const ShadowPass& shadow);
  void draw_background(const Intrinsics& k, const Lighting& lighting);  // the Earth and stars
  void draw_lit_items(const Intrinsics& k, const std::vector<DrawItem>& items, const Lighting& lighting,
                      const ShadowPass& shadow);
  struct Program;  // the shader and its uniform locations, in renderer.cpp (GL)
  GlContext context_;  // first member: current before the program and meshes exist
  std::unique_ptr<Program> program_;
  // Made on the first physical frame: a scene without lighting never creates them.
  std::unique_ptr<LitProgram> lit_;
  std::unique_ptr<ShadowMap> shadow_map_;
  std::vector<ShadowCaster> casters_;  // reused every shadow pass
  std::vector<std::unique_ptr<GpuMesh>> meshes_;
  std::uint64_t draw_count_ = 0;
  std::unique_ptr<EarthBackground> background_;  // made on the first visible Earth or stars
};

}  // namespace avt
