#pragma once
// Engine-internal (GL): the shader of a scene with a `lighting` block. Lambert and Blinn-Phong
// from the sun (scaled by irradiance and eclipse, masked by the shadow map), a diffuse bluish
// light from the Earth, and a small ambient. Scenes without the block never touch it: they
// keep the paper's Lambert + ambient program in renderer.cpp, bit for bit.
#include <Eigen/Core>

#include "engine/render/gl_object.h"

namespace avt {

struct Lighting;

class LitProgram {
 public:
  // Its uniforms, indexing the locations (names in lit_program.cpp).
  enum Uniform { kMvp, kModelView, kObjectId, kSun, kSunScale, kAmbient, kAlbedoDirection, kAlbedoRgb, kSpecularOn,
                 kShadowOn, kShadowMatrix, kShadowTexel, kNormalOffset, kUniformCount };

  LitProgram();  // needs a current GL context
  // Binds the program and sets the frame's lights; `C_to_shadow` maps C to the shadow map's
  // texture coordinates (ignored when shadows are off), `shadow_texel_m` is m per texel.
  void use(const Lighting& lighting, const Eigen::Matrix4f& C_to_shadow, GLuint shadow_texture, int shadow_size_px,
           float shadow_texel_m) const;
  // Per item: model-view-projection, the model-view (mesh M into C) and the mask id.
  void set_item(const Eigen::Matrix4f& mvp, const Eigen::Matrix4f& T_C_M, float object_id) const;

 private:
  GlProgram program_;
  GLint location_[kUniformCount] = {};
};

}  // namespace avt
