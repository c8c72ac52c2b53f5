#pragma once
// RAII owner of the ImGui context: created before the platform and renderer, destroyed last.
// No imgui.ini: the layout is fixed (panels/layout.h) and runs must not depend on saved state.
#include <imgui.h>

namespace avt {

class ImGuiContextOwner {
 public:
  ImGuiContextOwner() {
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui::StyleColorsDark();
    ImGuiStyle& style = ImGui::GetStyle();
    style.WindowRounding = 0;
    // The panels tile the window, so their background is the framebuffer's clear colour and
    // ImGui draws none: on llvmpipe that saves filling every pixel once more per frame.
    // Windows that float over others (help, tooltips) set their own background.
    background_ = style.Colors[ImGuiCol_WindowBg];
    background_.w = 1;
    style.Colors[ImGuiCol_WindowBg].w = 0;
  }
  ~ImGuiContextOwner() { ImGui::DestroyContext(); }
  ImGuiContextOwner(const ImGuiContextOwner&) = delete;
  ImGuiContextOwner& operator=(const ImGuiContextOwner&) = delete;

  // The colour the renderer clears to (RGBA, 0..1).
  ImVec4 background() const { return background_; }

 private:
  ImVec4 background_;
};

}  // namespace avt
