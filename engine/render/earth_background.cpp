#include "engine/render/earth_background.h"

#include <array>
#include <cmath>
#include <vector>

#include "engine/io/image_file.h"
#include "engine/render/background_cache.h"
#include "engine/io/input_error.h"
#include "engine/io/target_library.h"
#include "engine/render/cube_faces.h"
#include "engine/render/gl_object.h"
#include "engine/render/gl_program.h"
#include "engine/render/star_field.h"

namespace avt {

namespace {

constexpr double kGlowScaleHeightM = 25e3;  // m, how fast the limb glow fades above the surface

// A triangle that covers the viewport, carrying each corner's pixel coordinates in the view
// (image row 0 is GL row 0, as projection_from_intrinsics puts it). The fragment snaps them to
// its pixel's centre, so its ray is the same whatever the viewport's offset in the target.
const char* kEarthVertexShader = R"(#version 330 core
uniform vec2 size;  // W, H in px
out vec2 pixel;
void main() {
  vec2 ndc = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
  pixel = (ndc + 1.0) * 0.5 * size;
  gl_Position = vec4(ndc, 0.0, 1.0);
}
)";

// Lengths in units of the distance to the Earth's centre, R + h, so that float keeps the
// limb's angle exact. The disc is opaque; beyond it the limb glow fades out (alpha 0 there
// too, so the mask stays 0). llvmpipe runs this for every pixel: no trigonometry, and the
// texture is a cube map sampled by the surface normal.
const char* kEarthFragmentShader = R"(#version 330 core
in vec2 pixel;
uniform vec4 focal_centre;  // fx, fy, cx, cy in px
uniform vec3 nadir_C;       // unit, towards the Earth's centre
uniform float radius;       // R / (R + h)
uniform float glow_height;  // glow scale height / (R + h)
uniform vec3 sun_C;         // unit, the direction sunlight travels
uniform mat3 R_E_C;
uniform float irradiance;
uniform samplerCube albedo_map;
out vec4 out_color;
const vec3 kAirGlow = vec3(0.35, 0.55, 1.0);
void main() {
  vec2 centre_px = floor(pixel) + 0.5;
  vec3 d = normalize(vec3((centre_px - focal_centre.zw) / focal_centre.xy, 1.0));
  float b = dot(d, nadir_C);           // distance along the ray to the closest approach
  float miss2 = max(1.0 - b * b, 0.0); // squared closest-approach distance from the centre
  // The surface point (the nearest one for rays that miss, so the texture's derivatives
  // exist over every 2x2 quad).
  float t = b - sqrt(max(radius * radius - miss2, 0.0));
  vec3 normal_C = normalize(t * d - nadir_C);
  vec3 albedo = texture(albedo_map, R_E_C * normal_C).rgb;
  if (b > 0.0 && miss2 < radius * radius) {
    float mu = dot(normal_C, -sun_C);
    float day = smoothstep(-0.10, 0.10, mu);                      // soft terminator (twilight)
    float light = irradiance * (0.85 * max(mu, 0.0) + 0.15 * day);
    float edge = 1.0 - max(dot(normal_C, -d), 0.0);
    float rim = edge * edge * edge;                               // thicker air towards the limb
    out_color = vec4(clamp(mix(albedo, kAirGlow, 0.45 * rim) * light, 0.0, 1.0), 0.0);
    return;
  }
  // Beyond the limb: the air above the tangent point glows where the sun lights it.
  if (b <= 0.0) discard;
  float height = sqrt(miss2) - radius;
  vec3 tangent_C = (b * d - nadir_C) / sqrt(miss2);
  float glow = 0.3 * irradiance * exp(-height / glow_height) * smoothstep(-0.15, 0.15, dot(tangent_C, -sun_C));
  if (glow < 0.5 / 255.0) discard;
  out_color = vec4(kAirGlow * glow, 0.0);
}
)";

constexpr int kCubeFacePx = 256;  // px: the 1024-px map's equator is 4 faces of 256 px

// The albedo map as a mip-mapped cube map (engine/render/cube_faces.h).
GlTexture load_earth_texture() {
  const std::filesystem::path path = asset_dir() / "earth" / "earth.png";
  const Image8u3 image = read_image_rgb(path);
  if (image.empty())
    throw InputError(path.string(), "", "the Earth's texture is missing or unreadable (assets/generator writes it)");
  const std::array<Image8u3, 6> faces = cube_faces_from_equirect(image, kCubeFacePx);
  GlTexture texture(gl_generate(gl().GenTextures));
  gl().BindTexture(GL_TEXTURE_CUBE_MAP, texture.get());
  gl().PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (int face = 0; face < 6; ++face)
    gl().TexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGB8, kCubeFacePx, kCubeFacePx, 0, GL_RGB,
                    GL_UNSIGNED_BYTE, faces[face].data());
  gl().GenerateMipmap(GL_TEXTURE_CUBE_MAP);
  gl().TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  gl().TexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  return texture;
}

// Everything the background's pixels depend on, so equal keys give equal images.
BackgroundKey background_key(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_C) {
  BackgroundKey key{float(k.fx), float(k.fy), float(k.cx), float(k.cy), float(k.width_px), float(k.height_px),
                    float(view.visible), float(view.stars), float(view.altitude_m), float(view.irradiance),
                    float(view.star_brightness)};
  std::size_t next = 11;
  const auto add = [&](const auto& m) {
    for (int i = 0; i < m.size(); ++i) key[next++] = float(m.data()[i]);
  };
  add(view.nadir_C);
  add(view.R_C_E);
  add(view.R_C_I);
  add(sun_C);
  return key;
}

}  // namespace

double earth_angular_radius_rad(double altitude_m) { return std::asin(kEarthRadiusM / (kEarthRadiusM + altitude_m)); }

struct EarthBackground::Gl {
  GlProgram program{link_program(kEarthVertexShader, kEarthFragmentShader)};
  GLint focal_centre_location = gl().GetUniformLocation(program.get(), "focal_centre");
  GLint size_location = gl().GetUniformLocation(program.get(), "size");
  GLint nadir_location = gl().GetUniformLocation(program.get(), "nadir_C");
  GLint radius_location = gl().GetUniformLocation(program.get(), "radius");
  GLint glow_height_location = gl().GetUniformLocation(program.get(), "glow_height");
  GLint sun_location = gl().GetUniformLocation(program.get(), "sun_C");
  GLint R_E_C_location = gl().GetUniformLocation(program.get(), "R_E_C");
  GLint irradiance_location = gl().GetUniformLocation(program.get(), "irradiance");
  GlVertexArray empty{gl_generate(gl().GenVertexArrays)};  // core profile: a draw needs one bound
  GlTexture texture;                                    // loaded on the first visible Earth
};

EarthBackground::EarthBackground() : gl_(std::make_unique<Gl>()), cache_(std::make_unique<BackgroundCache>()) {
  gl().UseProgram(gl_->program.get());
  gl().Uniform1i(gl().GetUniformLocation(gl_->program.get(), "albedo_map"), 0);
}

EarthBackground::~EarthBackground() = default;

void EarthBackground::draw(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C) {
  // Drawn into the cache at its origin, then copied into this view's tile of the frame.
  GLint framebuffer = 0, viewport[4] = {0, 0, 0, 0};
  gl().GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &framebuffer);
  gl().GetIntegerv(GL_VIEWPORT, viewport);
  const BackgroundKey key = background_key(k, view, sun_direction_C);
  if (!cache_->holds(key, viewport[2], viewport[3])) {
    cache_->begin(key, viewport[2], viewport[3]);
    draw_passes(k, view, sun_direction_C);
  }
  cache_->blit_into(static_cast<GLuint>(framebuffer), viewport[0], viewport[1]);
  gl().Viewport(viewport[0], viewport[1], viewport[2], viewport[3]);
}

void EarthBackground::draw_passes(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C) {
  // Behind everything and at no depth: no depth test or write, and both faces of the passes.
  gl().Disable(GL_DEPTH_TEST);
  gl().DepthMask(GL_FALSE);
  gl().Disable(GL_CULL_FACE);
  if (view.visible) draw_earth(k, view, sun_direction_C);
  if (view.stars) {
    if (!stars_) stars_ = std::make_unique<StarField>();
    // Added over the glow; those behind the disc are not drawn (StarField::draw).
    const double cos_disc = view.visible ? std::cos(earth_angular_radius_rad(view.altitude_m)) : 2.0;
    stars_->draw(k, view.R_C_I, view.star_brightness, view.nadir_C.normalized(), cos_disc);
  }
  gl().DepthMask(GL_TRUE);
  gl().Enable(GL_DEPTH_TEST);
  gl().Enable(GL_CULL_FACE);
}

void EarthBackground::draw_earth(const Intrinsics& k, const EarthView& view, const Eigen::Vector3d& sun_direction_C) {
  if (!gl_->texture.get()) gl_->texture = load_earth_texture();
  const double centre_m = kEarthRadiusM + view.altitude_m;
  const Eigen::Vector3f nadir = view.nadir_C.normalized().cast<float>();
  const Eigen::Vector3f sun = sun_direction_C.normalized().cast<float>();
  const Eigen::Matrix3f R_E_C = view.R_C_E.transpose().cast<float>();
  gl().UseProgram(gl_->program.get());
  gl().Uniform4f(gl_->focal_centre_location, float(k.fx), float(k.fy), float(k.cx), float(k.cy));
  gl().Uniform2f(gl_->size_location, float(k.width_px), float(k.height_px));
  gl().Uniform3fv(gl_->nadir_location, 1, nadir.data());
  gl().Uniform1f(gl_->radius_location, float(kEarthRadiusM / centre_m));
  gl().Uniform1f(gl_->glow_height_location, float(kGlowScaleHeightM / centre_m));
  gl().Uniform3fv(gl_->sun_location, 1, sun.data());
  gl().UniformMatrix3fv(gl_->R_E_C_location, 1, GL_FALSE, R_E_C.data());  // column-major, as GL
  gl().Uniform1f(gl_->irradiance_location, float(view.irradiance));
  gl().ActiveTexture(GL_TEXTURE0);
  gl().BindTexture(GL_TEXTURE_CUBE_MAP, gl_->texture.get());
  gl().Enable(GL_TEXTURE_CUBE_MAP_SEAMLESS);  // filter across face edges (only cube maps heed it)
  gl().BindVertexArray(gl_->empty.get());
  gl().DrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace avt
