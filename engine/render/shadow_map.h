#pragma once
// Engine-internal (GL): the sun's shadow map. A depth-only pass seen from the sun, orthographic,
// fitted to the bounding spheres of everything that casts (the targets and the chaser's box),
// then sampled by the lit shader with a 3 x 3 percentage-closer filter.
#include <Eigen/Geometry>
#include <vector>

#include "engine/render/gl_object.h"
#include "engine/render/renderer.h"  // ShadowCaster

namespace avt {


class ShadowMap {
 public:
  explicit ShadowMap(int size_px);  // needs a current GL context
  // Draws the casters' depth as the sun sees them and returns the matrix that takes a point of
  // C to the map's texture coordinates (x, y in [0, 1]) and its window depth (z in [0, 1]).
  // Leaves the shadow framebuffer bound: the caller rebinds its target.
  Eigen::Matrix4f render(const Eigen::Vector3d& sun_direction_C, const std::vector<ShadowCaster>& casters);
  GLuint depth_texture() const { return depth_.get(); }
  int size_px() const { return size_px_; }
  // m per shadow-map texel of the last render: the lit shader's normal offset scales with it.
  float texel_m() const { return texel_m_; }

 private:
  int size_px_;
  GlTexture depth_;
  GlFramebuffer framebuffer_;
  GlProgram program_;
  GLint mvp_location_ = -1;
  float texel_m_ = 0;
};

// The orthographic sun view fitted to spheres (centre in C, radius m): maps C to clip space
// [-1, 1]^3, depth growing along the light's travel. Pure maths, for tests.
Eigen::Matrix4d sun_view_projection(const Eigen::Vector3d& sun_direction_C, const std::vector<Eigen::Vector4d>& spheres_C);

}  // namespace avt
