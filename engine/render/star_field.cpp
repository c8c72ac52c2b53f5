#include "engine/render/star_field.h"

#include <cmath>
#include <random>

#include "engine/render/gl_object.h"
#include "engine/render/gl_program.h"

namespace avt {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Each star's direction is projected through the intrinsics here, not through a clip matrix,
// so no near or far plane can cut it; stars behind the camera or behind the Earth's disc land
// outside the clip volume.
const char* kStarVertexShader = R"(#version 330 core
layout(location = 0) in vec4 star_I;  // xyz: unit direction in I; w: brightness
uniform mat3 R_C_I;
uniform vec4 focal_centre;  // fx, fy, cx, cy in px
uniform vec2 size;          // W, H in px
uniform float grey;
uniform vec3 nadir_C;      // unit, towards the Earth's centre
uniform float cos_disc;    // cos of the Earth's angular radius (> 1: no Earth)
out float level;
void main() {
  vec3 d = R_C_I * star_I.xyz;
  level = grey * star_I.w;
  if (d.z <= 1e-3 || dot(d, nadir_C) > cos_disc) {
    gl_Position = vec4(2.0, 2.0, 0.0, 1.0);
    return;
  }
  vec2 uv = focal_centre.xy * d.xy / d.z + focal_centre.zw;
  gl_Position = vec4(2.0 * uv / size - 1.0, 0.0, 1.0);
}
)";

const char* kStarFragmentShader = R"(#version 330 core
in float level;
out vec4 out_color;
void main() { out_color = vec4(level, level, level * 1.05, 0.0); }
)";

// Uniform in [0, 1) from one raw 32-bit draw (std's distributions differ between libraries).
double unit(std::mt19937& engine) { return engine() / 4294967296.0; }

}  // namespace

std::vector<Star> star_catalogue(int count, std::uint32_t seed) {
  std::mt19937 engine(seed);
  std::vector<Star> stars(static_cast<std::size_t>(count));
  for (Star& star : stars) {
    // Uniform on the sphere: z uniform in [-1, 1], azimuth uniform.
    const double z = 2.0 * unit(engine) - 1.0;
    const double azimuth = 2.0 * kPi * unit(engine);
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    star.direction_I = Eigen::Vector3d(r * std::cos(azimuth), r * std::sin(azimuth), z).cast<float>();
    // Most stars faint, a few bright: a steep power of a uniform draw.
    star.brightness = static_cast<float>(0.15 + 0.85 * std::pow(unit(engine), 8.0));
  }
  return stars;
}

struct StarField::Gl {
  GlProgram program{link_program(kStarVertexShader, kStarFragmentShader)};
  GLint R_C_I_location = gl().GetUniformLocation(program.get(), "R_C_I");
  GLint focal_centre_location = gl().GetUniformLocation(program.get(), "focal_centre");
  GLint size_location = gl().GetUniformLocation(program.get(), "size");
  GLint grey_location = gl().GetUniformLocation(program.get(), "grey");
  GLint nadir_location = gl().GetUniformLocation(program.get(), "nadir_C");
  GLint cos_disc_location = gl().GetUniformLocation(program.get(), "cos_disc");
  GlVertexArray vertex_array{gl_generate(gl().GenVertexArrays)};
  GlBuffer points{gl_generate(gl().GenBuffers)};
  GLsizei count = 0;
};

StarField::StarField() : gl_(std::make_unique<Gl>()) {
  std::vector<float> packed;
  for (const Star& star : star_catalogue()) packed.insert(packed.end(), {star.direction_I.x(), star.direction_I.y(), star.direction_I.z(), star.brightness});
  gl_->count = static_cast<GLsizei>(packed.size() / 4);
  gl().BindVertexArray(gl_->vertex_array.get());
  gl().BindBuffer(GL_ARRAY_BUFFER, gl_->points.get());
  gl().BufferData(GL_ARRAY_BUFFER, packed.size() * sizeof(float), packed.data(), GL_STATIC_DRAW);
  gl().EnableVertexAttribArray(0);
  gl().VertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 4 * sizeof(float), nullptr);
  gl().BindVertexArray(0);
}

StarField::~StarField() = default;

void StarField::draw(const Intrinsics& k, const Eigen::Matrix3d& R_C_I, double grey, const Eigen::Vector3d& nadir_C,
                     double cos_disc) {
  gl().UseProgram(gl_->program.get());
  const Eigen::Matrix3f rotation = R_C_I.cast<float>();
  gl().UniformMatrix3fv(gl_->R_C_I_location, 1, GL_FALSE, rotation.data());  // column-major, as GL
  gl().Uniform4f(gl_->focal_centre_location, float(k.fx), float(k.fy), float(k.cx), float(k.cy));
  gl().Uniform2f(gl_->size_location, float(k.width_px), float(k.height_px));
  gl().Uniform1f(gl_->grey_location, float(grey));
  const Eigen::Vector3f nadir = nadir_C.cast<float>();
  gl().Uniform3fv(gl_->nadir_location, 1, nadir.data());
  gl().Uniform1f(gl_->cos_disc_location, float(cos_disc));
  // Added to what is there (the limb glow); the alpha channel (object id) is kept.
  gl().Enable(GL_BLEND);
  gl().BlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
  gl().BindVertexArray(gl_->vertex_array.get());
  gl().DrawArrays(GL_POINTS, 0, gl_->count);
  gl().Disable(GL_BLEND);
}

}  // namespace avt
