#include "engine/render/lit_program.h"

#include <iterator>
#include <utility>

#include "engine/render/gl_program.h"
#include "engine/render/renderer.h"

namespace avt {

namespace {

// The vertex attributes are renderer.cpp's (GpuMesh's layout) plus Ks/Ns at location 4; the
// surface reaches the fragment stage as one interface block, in C.
const char* kLitVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position_M;
layout(location = 1) in vec3 normal_M;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 color;
layout(location = 4) in vec4 specular;  // Ks (rgb) and Ns (a)
uniform mat4 mvp;
uniform mat4 model_view;
out Surface { vec3 position_C; vec3 normal_C; vec2 uv; vec3 kd; vec4 ks_ns; } surface;
void main() {
  surface.position_C = (model_view * vec4(position_M, 1.0)).xyz;
  surface.normal_C = mat3(model_view) * normal_M;
  surface.uv = uv; surface.kd = color; surface.ks_ns = specular;
  gl_Position = mvp * vec4(position_M, 1.0);
}
)";

// Lights in C: sun_C and albedo_direction_C are the directions the light travels.
const char* kLitFragmentShader = R"(#version 330 core
in Surface { vec3 position_C; vec3 normal_C; vec2 uv; vec3 kd; vec4 ks_ns; } surface;
uniform sampler2D diffuse;
uniform sampler2DShadow shadow_map;
uniform vec3 sun_C;
uniform float sun_scale, ambient, specular_on, shadow_on, shadow_texel, normal_offset_m, object_id;
uniform vec3 albedo_direction_C, albedo_rgb;
uniform mat4 shadow_matrix;
out vec4 out_color;

// Share of the sun that reaches p: four bilinear compares half a texel apart, a smooth filter
// over 3 x 3 texels at less than half the cost of nine taps (llvmpipe shades on the CPU).
float sun_visibility(vec3 p, vec3 n) {
  vec4 s = shadow_matrix * vec4(p + n * normal_offset_m, 1.0);
  float lit = 0.0;
  for (int dx = 0; dx < 2; ++dx)
    for (int dy = 0; dy < 2; ++dy)
      lit += texture(shadow_map, vec3(s.xy + (vec2(dx, dy) - 0.5) * shadow_texel, s.z));
  return lit / 4.0;
}

void main() {
  vec3 n = normalize(surface.normal_C);
  vec3 l = -sun_C;
  float n_dot_l = dot(n, l);
  float visibility = (shadow_on > 0.5 && n_dot_l > 0.0) ? sun_visibility(surface.position_C, n) : 1.0;
  // Blinn-Phong: the half vector between the sun and the eye (the camera at C's origin).
  vec3 h = normalize(l + normalize(-surface.position_C));
  float highlight = n_dot_l > 0.0 ? pow(max(dot(n, h), 0.0), max(surface.ks_ns.a, 1.0)) : 0.0;
  vec3 base = surface.kd * texture(diffuse, surface.uv).rgb;
  float earth = max(dot(n, -albedo_direction_C), 0.0);
  vec3 sunlit = base * max(n_dot_l, 0.0) + specular_on * surface.ks_ns.rgb * highlight;
  out_color = vec4(base * (ambient + albedo_rgb * earth) + sun_scale * visibility * sunlit, object_id);
}
)";

// Uniform names, in the order of LitProgram::Uniform.
constexpr const char* kUniformNames[] = {"mvp", "model_view", "object_id", "sun_C", "sun_scale", "ambient",
                                         "albedo_direction_C", "albedo_rgb", "specular_on", "shadow_on",
                                         "shadow_matrix", "shadow_texel", "normal_offset_m"};
static_assert(std::size(kUniformNames) == LitProgram::kUniformCount);

}  // namespace

LitProgram::LitProgram() : program_(link_program(kLitVertexShader, kLitFragmentShader)) {
  const GLuint p = program_.get();
  for (int i = 0; i < kUniformCount; ++i) location_[i] = gl().GetUniformLocation(p, kUniformNames[i]);
  gl().UseProgram(p);
  gl().Uniform1i(gl().GetUniformLocation(p, "diffuse"), 0);
  gl().Uniform1i(gl().GetUniformLocation(p, "shadow_map"), 1);
}

void LitProgram::use(const Lighting& lighting, const Eigen::Matrix4f& C_to_shadow, GLuint shadow_texture,
                     int shadow_size_px, float shadow_texel_m) const {
  gl().UseProgram(program_.get());
  const Eigen::Vector3f sun = lighting.sun_direction_C.normalized().cast<float>();
  const Eigen::Vector3f albedo_direction = lighting.albedo_direction_C.normalized().cast<float>();
  const Eigen::Vector3f albedo_rgb = lighting.albedo_rgb.cast<float>();
  gl().Uniform3fv(location_[kSun], 1, sun.data());
  gl().Uniform3fv(location_[kAlbedoDirection], 1, albedo_direction.data());
  gl().Uniform3fv(location_[kAlbedoRgb], 1, albedo_rgb.data());
  gl().UniformMatrix4fv(location_[kShadowMatrix], 1, GL_FALSE, C_to_shadow.data());
  const bool shadows = lighting.shadows && shadow_texture != 0;
  // One and a half texels along the normal keep grazing faces out of their own shadow.
  const std::pair<Uniform, double> scalars[] = {
      {kSunScale, lighting.sun_scale}, {kAmbient, lighting.ambient}, {kSpecularOn, lighting.specular ? 1.0 : 0.0},
      {kShadowOn, shadows ? 1.0 : 0.0}, {kShadowTexel, shadow_size_px > 0 ? 1.0 / shadow_size_px : 0.0},
      {kNormalOffset, 1.5 * shadow_texel_m}};
  for (const auto& [uniform, value] : scalars) gl().Uniform1f(location_[uniform], static_cast<float>(value));
  gl().ActiveTexture(GL_TEXTURE1);
  gl().BindTexture(GL_TEXTURE_2D, shadow_texture);
  gl().ActiveTexture(GL_TEXTURE0);
}

void LitProgram::set_item(const Eigen::Matrix4f& mvp, const Eigen::Matrix4f& T_C_M, float object_id) const {
  gl().UniformMatrix4fv(location_[kMvp], 1, GL_FALSE, mvp.data());
  gl().UniformMatrix4fv(location_[kModelView], 1, GL_FALSE, T_C_M.data());
  gl().Uniform1f(location_[kObjectId], object_id);
}

}  // namespace avt
