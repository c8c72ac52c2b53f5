#include "engine/render/renderer.h"

#include "engine/render/gl_object.h"
#include "engine/render/gl_program.h"
#include "engine/render/gpu_mesh.h"
#include "engine/render/lit_program.h"
#include "engine/render/shadow_map.h"

namespace avt {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position_M;
layout(location = 1) in vec3 normal_M;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec3 color;
uniform mat4 mvp;
uniform mat3 normal_matrix;
out vec3 normal_C;
out vec2 frag_uv;
out vec3 frag_color;
void main() {
  normal_C = normal_matrix * normal_M;
  frag_uv = uv;
  frag_color = color;
  gl_Position = mvp * vec4(position_M, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 normal_C;
in vec2 frag_uv;
in vec3 frag_color;
uniform sampler2D diffuse;
uniform vec3 sun_C;
uniform float ambient;
uniform float object_id;
out vec4 out_color;
void main() {
  float lambert = max(dot(normalize(normal_C), -sun_C), 0.0);
  vec3 albedo = frag_color * texture(diffuse, frag_uv).rgb;
  out_color = vec4(albedo * (ambient + (1.0 - ambient) * lambert), object_id);
}
)";

}  // namespace

Eigen::Matrix4f projection_from_intrinsics(const Intrinsics& k) {
  // x_ndc = 2u/W - 1 and y_ndc = 2v/H - 1 with u = fx x/z + cx, v = fy y/z + cy; w = z.
  const double n = k.near_m, f = k.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx / k.width_px;
  p(0, 2) = 2.0 * k.cx / k.width_px - 1.0;
  p(1, 1) = 2.0 * k.fy / k.height_px;
  p(1, 2) = 2.0 * k.cy / k.height_px - 1.0;
  p(2, 2) = (f + n) / (f - n);
  p(2, 3) = -2.0 * f * n / (f - n);
  p(3, 2) = 1.0;
  return p.cast<float>();
}

struct Renderer::Program {
  GlProgram program{link_program(kVertexShader, kFragmentShader)};
  GLint mvp_location = gl().GetUniformLocation(program.get(), "mvp");
  GLint normal_matrix_location = gl().GetUniformLocation(program.get(), "normal_matrix");
  GLint sun_location = gl().GetUniformLocation(program.get(), "sun_C");
  GLint ambient_location = gl().GetUniformLocation(program.get(), "ambient");
  GLint id_location = gl().GetUniformLocation(program.get(), "object_id");
};

Renderer::Renderer() : program_(std::make_unique<Program>()) {
  gl().UseProgram(program_->program.get());
  gl().Uniform1i(gl().GetUniformLocation(program_->program.get(), "diffuse"), 0);
}

// Meshes and the program go before the context (reverse member order), freed in this context:
// GL names are per context, so freeing them while another is current would delete its objects.
Renderer::~Renderer() { context_.make_current(); }

const GpuMesh& Renderer::upload(const MeshData& mesh) {
  context_.make_current();
  meshes_.push_back(std::make_unique<GpuMesh>(mesh));
  return *meshes_.back();
}

void Renderer::draw(RenderTarget& target, const Intrinsics& k, const std::vector<DrawItem>& items,
                    const Lighting& lighting) {
  ++draw_count_;
  // The shadow pass before the camera's clear: llvmpipe writes a cleared target out whenever
  // another framebuffer is bound, so drawing the map first saves a full-frame store and load.
  context_.make_current();
  const ShadowPass shadow = shadow_pass(items, lighting, k.fx);
  begin_frame(target);
  draw_items(k, items, lighting, shadow);
}

void Renderer::draw_tiles(RenderTarget& target, const Intrinsics& k, const std::vector<TiledView>& views) {
  ++draw_count_;
  begin_frame(target);
  for (const TiledView& view : views) {
    // Each lit view has its own sun's-eye map, drawn between the tiles.
    const ShadowPass shadow = shadow_pass(*view.items, view.lighting, k.fx);
    if (shadow.texture != 0) target.bind();
    // The projection puts image row 0 at GL row 0, so a tile's GL y is its image row.
    gl().Viewport(view.x_px, view.y_px, k.width_px, k.height_px);
    draw_items(k, *view.items, view.lighting, shadow);
  }
}

void Renderer::begin_frame(RenderTarget& target) {
  context_.make_current();
  target.bind();
  gl().ClearColor(0, 0, 0, 0);
  gl().Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl().Enable(GL_DEPTH_TEST);
  // The y-down projection mirrors the image, so outward counter-clockwise faces arrive clockwise.
  gl().Enable(GL_CULL_FACE);
  gl().FrontFace(GL_CW);
  gl().UseProgram(program_->program.get());
}

void Renderer::draw_items(const Intrinsics& k, const std::vector<DrawItem>& items, const Lighting& lighting,
                          const ShadowPass& shadow) {
  // The Earth and the stars first, behind everything, writing neither depth nor object id.
  if (lighting.earth.visible || lighting.earth.stars) draw_background(k, lighting);
  if (lighting.physical) {
    draw_lit_items(k, items, lighting, shadow);
    return;
  }
  const Eigen::Vector3f sun = lighting.sun_direction_C.normalized().cast<float>();
  gl().Uniform3fv(program_->sun_location, 1, sun.data());
  gl().Uniform1f(program_->ambient_location, static_cast<float>(lighting.ambient));
  const Eigen::Matrix4f projection = projection_from_intrinsics(k);
  for (const DrawItem& item : items) {
    const Eigen::Matrix4f mvp = projection * item.T_C_M.matrix().cast<float>();
    const Eigen::Matrix3f normal_matrix = item.T_C_M.linear().cast<float>();
    gl().UniformMatrix4fv(program_->mvp_location, 1, GL_FALSE, mvp.data());  // Eigen is column-major like GL
    gl().UniformMatrix3fv(program_->normal_matrix_location, 1, GL_FALSE, normal_matrix.data());
    gl().Uniform1f(program_->id_location, item.id / 255.0f);
    item.mesh->draw();
  }
}

void Renderer::draw_background(const Intrinsics& k, const Lighting& lighting) {
  if (!background_) background_ = std::make_unique<EarthBackground>();  // first use: compiles its shaders
  background_->draw(k, lighting.earth, lighting.sun_direction_C);
  gl().UseProgram(program_->program.get());
}

Renderer::ShadowPass Renderer::shadow_pass(const std::vector<DrawItem>& items, const Lighting& lighting,
                                           double fx_px) {
  ShadowPass pass;
  // A sun that is off casts nothing; the paper's sky has no shadows.
  if (!lighting.physical || !lighting.shadows || lighting.sun_scale <= 0 || items.empty()) return pass;
  if (!shadow_map_) shadow_map_ = std::make_unique<ShadowMap>();
  casters_.clear();
  for (const DrawItem& item : items) casters_.push_back({item.mesh, item.T_C_M, true});
  if (lighting.shadow_caster.mesh != nullptr)
    casters_.push_back({lighting.shadow_caster.mesh, lighting.shadow_caster.T_C_M, false});
  pass.C_to_shadow = shadow_map_->render(lighting.sun_direction_C, casters_, fx_px);
  pass.texture = shadow_map_->depth_texture();
  return pass;
}

void Renderer::draw_lit_items(const Intrinsics& k, const std::vector<DrawItem>& items, const Lighting& lighting,
                              const ShadowPass& shadow) {
  if (!lit_) lit_ = std::make_unique<LitProgram>();
  lit_->use(lighting, shadow.C_to_shadow, shadow.texture, shadow_map_ ? shadow_map_->size_px() : 0,
            shadow_map_ ? shadow_map_->texel_m() : 0.0f);
  const Eigen::Matrix4f projection = projection_from_intrinsics(k);
  for (const DrawItem& item : items) {
    const Eigen::Matrix4f T_C_M = item.T_C_M.matrix().cast<float>();
    lit_->set_item(projection * T_C_M, T_C_M, item.id / 255.0f);
    item.mesh->draw();
  }
  // The next view of a batch may be unlit.
  gl().UseProgram(program_->program.get());
}

}  // namespace avt
