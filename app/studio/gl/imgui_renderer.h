#pragma once
// Draws ImGui's draw lists with GL 3.3 core through a UiGl table: the studio's one renderer
// for both the window and the offscreen mode.
//
// Why not libimgui's imgui_impl_opengl3: its loader (imgl3w) is hard-wired inside
// ImGui_ImplOpenGL3_Init to dlopen("libGL.so.1") and glXGetProcAddressARB, which cannot reach
// an OSMesa context (checked: imgl3wInit fails with GL3W_ERROR_OPENGL_VERSION when only OSMesa
// is current), and its GL2 sibling calls the global gl* symbols. This is the same algorithm
// (orthographic projection, one scissored indexed draw per command) on a table the context
// provider fills, so the window and the screenshots are drawn by identical code.
#include <imgui.h>

#include "app/studio/gl/ui_gl_name.h"

namespace avt {

class ImGuiRenderer {
 public:
  // Needs the UI context current and ImGui's context created; builds the font atlas texture.
  // `background`: the colour each frame starts from (RGBA, 0..1).
  ImGuiRenderer(const UiGl& gl, ImVec4 background);
  ~ImGuiRenderer();
  ImGuiRenderer(const ImGuiRenderer&) = delete;
  ImGuiRenderer& operator=(const ImGuiRenderer&) = delete;

  // Clears the framebuffer and draws one frame of ImGui output into it.
  void render(const ImDrawData& draw_data, int framebuffer_width_px, int framebuffer_height_px);

 private:
  void setup_state(const ImDrawData& draw_data, int width_px, int height_px);

  const UiGl& gl_;
  UiGlName program_;
  UiGlName vertex_array_;
  UiGlName vertices_;
  UiGlName indices_;
  UiGlName font_texture_;
  GLint projection_location_ = -1;
  ImVec4 background_;
};

}  // namespace avt
