#include "app/studio/panels/recovery_banner.h"

#include "app/studio/widgets/named_widgets.h"

namespace avt {

void RecoveryBanner::draw(const PanelContext& ctx) {
  if (!offered_) return;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x / 2, display.y / 3), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  const int flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                    ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Unsaved edits recovered", nullptr, flags)) {
    const SceneSpec& scene = offered_->scene;
    ImGui::Text("A studio ended at %s with unsaved edits of \"%s\"", offered_->saved_at.c_str(), scene.name.c_str());
    ImGui::Text("(%zu target%s; from %s).", scene.targets.size(), scene.targets.size() == 1 ? "" : "s",
                scene.source_file.empty() ? "an unsaved scene" : scene.source_file.c_str());
    if (named_button(ctx.widgets, "recovery/restore", "Restore the edits")) {
      ctx.emit(ui::EditScene{scene});
      offered_.reset();
    }
    ImGui::SameLine();
    if (named_button(ctx.widgets, "recovery/discard", "Discard them")) offered_.reset();
  }
  ImGui::End();
}

}  // namespace avt
