#pragma once
// Engine-internal (GL): the sun's shadow map. A depth-only pass seen from the sun, orthographic,
// its footprint fitted to the bounding spheres of what receives shadows (the targets; the
// chaser's box only casts) and its depth range to everything that casts, then sampled by the
// lit shader with a 3 x 3 percentage-closer filter. Its size follows the image: the smallest
// power of two whose texel is at most one camera pixel at the nearest receiver's centre, so a
// target at the paper's 5 m needs a 256² map where a fixed fit over the chaser and the target
// needed 2048²: on llvmpipe the pass's cost is its fragments (issue 29, "Speed").
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "engine/render/gl_object.h"
#include "engine/render/renderer.h"  // ShadowCaster

namespace avt {


// Map sizes, px per side: the smallest and largest the fit may choose.
inline constexpr int kShadowMapMinPx = 256;
inline constexpr int kShadowMapMaxPx = 2048;

class ShadowMap {
 public:
  ShadowMap();  // needs a current GL context
  // Draws the casters' depth as the sun sees them and returns the matrix that takes a point of
  // C to the map's texture coordinates (x, y in [0, 1]) and its window depth (z in [0, 1]).
  // fx_px is the camera's focal length (px), which sets the map's size. Leaves the shadow
  // framebuffer bound: the caller rebinds its target.
  Eigen::Matrix4f render(const Eigen::Vector3d& sun_direction_C, const std::vector<ShadowCaster>& casters, double fx_px);
  GLuint depth_texture() const;  // of the last render
  int size_px() const;           // px per side, of the last render
  // m per shadow-map texel of the last render: the lit shader's normal offset scales with it.
  float texel_m() const { return texel_m_; }

 private:
  // One depth texture and its framebuffer per size, made on first use (at most four).
  struct Level {
    int size_px = 0;
    GlTexture depth;
    GlFramebuffer framebuffer;
  };
  Level& level(int size_px);
  std::vector<std::unique_ptr<Level>> levels_;
  Level* last_ = nullptr;
  GlProgram program_;
  GLint mvp_location_ = -1;
  float texel_m_ = 0;
};

// A sphere in C: centre (m) and radius (m), and whether it receives shadows or only casts.
struct ShadowSphere {
  Eigen::Vector3d center_C = Eigen::Vector3d::Zero();
  double radius_m = 0;
  bool receives = true;
};

// The orthographic sun view over spheres: its footprint across the light covers the receivers,
// its depth every sphere (a caster outside the footprint cannot shadow a receiver). Maps C to
// clip space [-1, 1]^3, depth growing along the light's travel. Pure maths, for tests.
Eigen::Matrix4d sun_view_projection(const Eigen::Vector3d& sun_direction_C, const std::vector<ShadowSphere>& spheres);

// The map's px per side for a footprint of footprint_m across: texels at most one camera
// pixel (z / fx) at depth receiver_z_m (the usual texel-per-pixel match), a power of two
// within [kShadowMapMinPx, kShadowMapMaxPx].
int shadow_map_size_px(double footprint_m, double receiver_z_m, double fx_px);

}  // namespace avt
