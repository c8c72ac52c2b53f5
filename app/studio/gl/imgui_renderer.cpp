// ImGui draw lists on GL 3.3 core, through the UI's function table.
//
// [SECTION] index
//   shaders            position/uv/colour in, texture times colour out
//   ImGuiRenderer()    program, vertex layout, font atlas
//   setup_state()      blending, scissor, orthographic projection
//   render()           one scissored indexed draw per ImDrawCmd
#include "app/studio/gl/imgui_renderer.h"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace avt {

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 color;
uniform mat4 projection;
out vec2 frag_uv;
out vec4 frag_color;
void main() {
  frag_uv = uv;
  frag_color = color;
  gl_Position = projection * vec4(position, 0.0, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec2 frag_uv;
in vec4 frag_color;
uniform sampler2D image;
out vec4 out_color;
void main() { out_color = frag_color * texture(image, frag_uv); }
)";

// Compiles one stage; the shader object is only needed until the program is linked.
GLuint compile(const UiGl& gl, GLenum kind, const char* source) {
  const GLuint shader = gl.CreateShader(kind);
  gl.ShaderSource(shader, 1, &source, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    gl.GetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl.DeleteShader(shader);
    throw std::runtime_error(std::string("UI shader compile failed: ") + log);
  }
  return shader;
}

UiGlName link_program(const UiGl& gl) {
  const GLuint vertex = compile(gl, GL_VERTEX_SHADER, kVertexShader);
  const GLuint fragment = compile(gl, GL_FRAGMENT_SHADER, kFragmentShader);
  UiGlName program = make_ui_program(gl, gl.CreateProgram());
  gl.AttachShader(program.get(), vertex);
  gl.AttachShader(program.get(), fragment);
  gl.LinkProgram(program.get());
  gl.DeleteShader(vertex);
  gl.DeleteShader(fragment);
  GLint ok = 0;
  gl.GetProgramiv(program.get(), GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("UI shader link failed");
  return program;
}

}  // namespace

ImGuiRenderer::ImGuiRenderer(const UiGl& gl, ImVec4 background)
    : gl_(gl),
      program_(link_program(gl)),
      vertex_array_(make_ui_vertex_array(gl)),
      vertices_(make_ui_buffer(gl)),
      indices_(make_ui_buffer(gl)),
      font_texture_(make_ui_texture(gl)),
      background_(background) {
  projection_location_ = gl.GetUniformLocation(program_.get(), "projection");
  gl.UseProgram(program_.get());
  gl.Uniform1i(gl.GetUniformLocation(program_.get(), "image"), 0);

  // Vertex layout of ImDrawVert, recorded once in the vertex array.
  gl.BindVertexArray(vertex_array_.get());
  gl.BindBuffer(GL_ARRAY_BUFFER, vertices_.get());
  gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.get());
  gl.EnableVertexAttribArray(0);
  gl.EnableVertexAttribArray(1);
  gl.EnableVertexAttribArray(2);
  const auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), offset(offsetof(ImDrawVert, pos)));
  gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(ImDrawVert), offset(offsetof(ImDrawVert, uv)));
  gl.VertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(ImDrawVert), offset(offsetof(ImDrawVert, col)));

  // The font atlas, uploaded once.
  ImGuiIO& io = ImGui::GetIO();
  unsigned char* pixels = nullptr;
  int width = 0, height = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &width, &height);
  gl.BindTexture(GL_TEXTURE_2D, font_texture_.get());
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
  io.Fonts->SetTexID(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(font_texture_.get())));
  // Draw lists may exceed 64k vertices: we honour ImDrawCmd::VtxOffset.
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  io.BackendRendererName = "avt_studio_gl33";
}

ImGuiRenderer::~ImGuiRenderer() { ImGui::GetIO().Fonts->SetTexID(ImTextureID{}); }

void ImGuiRenderer::setup_state(const ImDrawData& d, int width_px, int height_px) {
  // Straight alpha blending, scissored, no depth test or culling (as imgui_impl_opengl3).
  gl_.Enable(GL_BLEND);
  gl_.BlendEquation(GL_FUNC_ADD);
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_DEPTH_TEST);
  gl_.Disable(GL_STENCIL_TEST);
  gl_.Enable(GL_SCISSOR_TEST);
  gl_.Viewport(0, 0, width_px, height_px);
  // Orthographic map of ImGui's display rectangle (y down) onto clip space.
  const float l = d.DisplayPos.x, r = d.DisplayPos.x + d.DisplaySize.x;
  const float t = d.DisplayPos.y, b = d.DisplayPos.y + d.DisplaySize.y;
  const float projection[16] = {2.0f / (r - l),    0, 0, 0, 0, 2.0f / (t - b), 0, 0, 0, 0, -1, 0,
                                (r + l) / (l - r), (t + b) / (b - t), 0, 1};
  gl_.UseProgram(program_.get());
  gl_.UniformMatrix4fv(projection_location_, 1, GL_FALSE, projection);
  gl_.ActiveTexture(GL_TEXTURE0);
  gl_.BindVertexArray(vertex_array_.get());
  gl_.BindBuffer(GL_ARRAY_BUFFER, vertices_.get());
}

void ImGuiRenderer::render(const ImDrawData& d, int width_px, int height_px) {
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Viewport(0, 0, width_px, height_px);
  gl_.ClearColor(background_.x, background_.y, background_.z, background_.w);
  gl_.Clear(GL_COLOR_BUFFER_BIT);
  if (width_px <= 0 || height_px <= 0) return;
  setup_state(d, width_px, height_px);
  const ImVec2 clip_offset = d.DisplayPos;
  const ImVec2 clip_scale = d.FramebufferScale;
  for (int n = 0; n < d.CmdListsCount; ++n) {
    const ImDrawList& list = *d.CmdLists[n];
    // Each list's vertices and indices are streamed whole (orphaning the previous storage).
    gl_.BufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.VtxBuffer.Size) * sizeof(ImDrawVert),
                   list.VtxBuffer.Data, GL_STREAM_DRAW);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(list.IdxBuffer.Size) * sizeof(ImDrawIdx),
                   list.IdxBuffer.Data, GL_STREAM_DRAW);
    for (const ImDrawCmd& cmd : list.CmdBuffer) {
      if (cmd.UserCallback) {
        if (cmd.UserCallback == ImDrawCallback_ResetRenderState)
          setup_state(d, width_px, height_px);
        else
          cmd.UserCallback(&list, &cmd);
        continue;
      }
      // Clip rectangle in framebuffer pixels; GL's scissor origin is the bottom-left corner.
      const ImVec2 lo((cmd.ClipRect.x - clip_offset.x) * clip_scale.x, (cmd.ClipRect.y - clip_offset.y) * clip_scale.y);
      const ImVec2 hi((cmd.ClipRect.z - clip_offset.x) * clip_scale.x, (cmd.ClipRect.w - clip_offset.y) * clip_scale.y);
      if (hi.x <= lo.x || hi.y <= lo.y) continue;
      gl_.Scissor(static_cast<GLint>(lo.x), static_cast<GLint>(height_px - hi.y), static_cast<GLsizei>(hi.x - lo.x),
                  static_cast<GLsizei>(hi.y - lo.y));
      gl_.BindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
      const auto first_index = reinterpret_cast<const void*>(static_cast<std::uintptr_t>(cmd.IdxOffset * sizeof(ImDrawIdx)));
      gl_.DrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount),
                                 sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT, first_index,
                                 static_cast<GLint>(cmd.VtxOffset));
    }
  }
}

}  // namespace avt
