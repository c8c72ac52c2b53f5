#include "engine/render/shadow_map.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "engine/render/gl_program.h"
#include "engine/render/gpu_mesh.h"

namespace avt {

namespace {

const char* kDepthVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position_M;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(position_M, 1.0); }
)";

const char* kDepthFragmentShader = R"(#version 330 core
void main() {}
)";

}  // namespace

Eigen::Matrix4d sun_view_projection(const Eigen::Vector3d& sun_direction_C, const std::vector<ShadowSphere>& spheres) {
  // Light frame L: z along the light's travel, x and y any orthonormal pair across it.
  const Eigen::Vector3d z = sun_direction_C.normalized();
  const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d x = helper.cross(z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d R_L_C;
  R_L_C << x.transpose(), y.transpose(), z.transpose();
  // Across the light, the box around the receivers; along it, around every sphere, so a
  // caster between the sun and a receiver (the chaser's box) still lands in the map.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max());
  Eigen::Vector3d hi = -lo;
  bool any_receiver = false;
  for (const ShadowSphere& s : spheres) any_receiver |= s.receives;
  for (const ShadowSphere& s : spheres) {
    const Eigen::Vector3d c_L = R_L_C * s.center_C;
    lo.z() = std::min(lo.z(), c_L.z() - s.radius_m);
    hi.z() = std::max(hi.z(), c_L.z() + s.radius_m);
    if (!s.receives && any_receiver) continue;
    lo.head<2>() = lo.head<2>().cwiseMin((c_L.head<2>().array() - s.radius_m).matrix());
    hi.head<2>() = hi.head<2>().cwiseMax((c_L.head<2>().array() + s.radius_m).matrix());
  }
  // A square footprint (texels equal on both axes) and a little depth margin.
  const double half = 0.5 * std::max(hi.x() - lo.x(), hi.y() - lo.y()) * 1.01;
  const Eigen::Vector2d mid = 0.5 * (lo.head<2>() + hi.head<2>());
  const double near = lo.z() - 0.01, far = hi.z() + 0.01;
  Eigen::Matrix4d ortho = Eigen::Matrix4d::Identity();
  ortho(0, 0) = 1.0 / half;
  ortho(0, 3) = -mid.x() / half;
  ortho(1, 1) = 1.0 / half;
  ortho(1, 3) = -mid.y() / half;
  ortho(2, 2) = 2.0 / (far - near);
  ortho(2, 3) = -(far + near) / (far - near);
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
  view.topLeftCorner<3, 3>() = R_L_C;
  return ortho * view;
}

int shadow_map_size_px(double footprint_m, double receiver_z_m, double fx_px) {
  // A receiver centre nearer than 10 cm (the camera inside the target) is held at 10 cm.
  const double wanted_texel_m = std::max(receiver_z_m, 0.1) / fx_px;
  int size = kShadowMapMinPx;
  while (size < kShadowMapMaxPx && footprint_m / size > wanted_texel_m) size *= 2;
  return size;
}

ShadowMap::ShadowMap()
    : program_(link_program(kDepthVertexShader, kDepthFragmentShader)),
      mvp_location_(gl().GetUniformLocation(program_.get(), "mvp")) {}

ShadowMap::Level& ShadowMap::level(int size_px) {
  for (const std::unique_ptr<Level>& l : levels_)
    if (l->size_px == size_px) return *l;
  auto l = std::make_unique<Level>(Level{size_px, GlTexture(gl_generate(gl().GenTextures)),
                                                GlFramebuffer(gl_generate(gl().GenFramebuffers))});
  // A depth texture compared in the sampler (sampler2DShadow), bilinear for hardware PCF.
  gl().BindTexture(GL_TEXTURE_2D, l->depth.get());
  gl().TexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, size_px, size_px, 0, GL_DEPTH_COMPONENT, GL_FLOAT, nullptr);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  gl().TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  gl().BindFramebuffer(GL_FRAMEBUFFER, l->framebuffer.get());
  gl().FramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, l->depth.get(), 0);
  gl().DrawBuffer(GL_NONE);
  gl().ReadBuffer(GL_NONE);
  if (gl().CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("shadow-map framebuffer is incomplete");
  levels_.push_back(std::move(l));
  return *levels_.back();
}

GLuint ShadowMap::depth_texture() const { return last_ != nullptr ? last_->depth.get() : 0; }
int ShadowMap::size_px() const { return last_ != nullptr ? last_->size_px : 0; }

Eigen::Matrix4f ShadowMap::render(const Eigen::Vector3d& sun_direction_C, const std::vector<ShadowCaster>& casters,
                                  double fx_px) {
  std::vector<ShadowSphere> spheres;
  spheres.reserve(casters.size());
  double receiver_z_m = std::numeric_limits<double>::max();
  for (const ShadowCaster& c : casters) {
    const Eigen::Vector3d center_C = c.T_C_M * c.mesh->center_M().cast<double>();
    spheres.push_back({center_C, c.mesh->radius_m(), c.receives});
    if (c.receives) receiver_z_m = std::min(receiver_z_m, center_C.z());
  }
  const Eigen::Matrix4d light = sun_view_projection(sun_direction_C, spheres);
  // The map spans 2 / |row 0 of the rotation part| metres across.
  const double footprint_m = 2.0 / light.block<1, 3>(0, 0).norm();
  Level& l = level(shadow_map_size_px(footprint_m, receiver_z_m, fx_px));
  last_ = &l;
  texel_m_ = static_cast<float>(footprint_m / l.size_px);
  gl().BindFramebuffer(GL_FRAMEBUFFER, l.framebuffer.get());
  gl().Viewport(0, 0, l.size_px, l.size_px);
  gl().Clear(GL_DEPTH_BUFFER_BIT);
  // It may run before the camera's frame sets its state (Renderer::draw).
  gl().Enable(GL_DEPTH_TEST);
  // Both faces cast (thin panels), pushed back a little by slope against acne.
  gl().Disable(GL_CULL_FACE);
  gl().Enable(GL_POLYGON_OFFSET_FILL);
  gl().PolygonOffset(1.5f, 2.0f);
  gl().UseProgram(program_.get());
  for (const ShadowCaster& c : casters) {
    const Eigen::Matrix4f mvp = (light * c.T_C_M.matrix()).cast<float>();
    gl().UniformMatrix4fv(mvp_location_, 1, GL_FALSE, mvp.data());
    c.mesh->draw_geometry();
  }
  gl().Disable(GL_POLYGON_OFFSET_FILL);
  gl().Enable(GL_CULL_FACE);
  // Clip space [-1, 1] to texture space [0, 1].
  Eigen::Matrix4d to_texture = Eigen::Matrix4d::Identity() * 0.5;
  to_texture(3, 3) = 1.0;
  to_texture.topRightCorner<3, 1>().setConstant(0.5);
  return (to_texture * light).cast<float>();
}

}  // namespace avt
