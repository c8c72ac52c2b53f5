#include "app/studio/panels/panel_window.h"

#include <imgui.h>

namespace avt {

PanelWindow::PanelWindow(const char* title, const PanelRect& rect, int extra_flags) {
  ImGui::SetNextWindowPos(rect.position, ImGuiCond_Always);
  ImGui::SetNextWindowSize(rect.size, ImGuiCond_Always);
  const int flags = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus | extra_flags;
  visible_ = ImGui::Begin(title, nullptr, flags);
}

PanelWindow::~PanelWindow() { ImGui::End(); }

}  // namespace avt
