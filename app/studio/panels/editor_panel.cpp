#include "app/studio/panels/editor_panel.h"

#include <imgui_stdlib.h>

#include <random>

#include "app/studio/model/scene_edits.h"
#include "app/studio/panels/edit_fields.h"
#include "app/studio/panels/panel_window.h"
#include "app/studio/panels/scene_params_editor.h"
#include "app/studio/panels/target_editor.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {
const ImVec4 kErrorColour(1.0f, 0.4f, 0.35f, 1);
const ImVec4 kPendingColour(1.0f, 0.8f, 0.3f, 1);
const ImVec4 kNoteColour(0.6f, 0.8f, 1.0f, 1);

// Sky edits reach the running episode at once (UiModel::apply_live) while nothing else waits.
void live_note() {
  ImGui::TextColored(kNoteColour, "applied live: the episode goes on under the new sky");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The next frame renders with these settings; the physics and the step count go on.\n"
                      "The episode's sun, Earth and sensor values are drawn again as a reset with its\n"
                      "seed would (the sensor noise restarts). While other edits are pending, Reset\n"
                      "applies everything together. The sun can be dragged in the observer (sun on).");
}

// A collapsible section with its own ID scope (sections share labels such as "mass kg");
// true when `edit` changed something.
template <typename Edit>
bool section(const char* title, ImGuiTreeNodeFlags flags, Edit&& edit) {
  if (!ImGui::CollapsingHeader(title, flags)) return false;
  ImGui::PushID(title);
  const bool changed = edit();
  ImGui::PopID();
  return changed;
}
}  // namespace

void EditorPanel::draw(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Scene editor", rect);
  if (!window.visible()) return;
  const UiModel& m = ctx.model;
  if (!scene_path_set_) {
    scene_path_ = m.draft().source_file.string();
    scene_path_set_ = true;
  }
  draw_file(ctx);

  // The engine's verdict on the edits, and whether a reset is needed to apply them.
  if (!m.draft_refusal().empty())
    ImGui::TextColored(kErrorColour, "%s", m.draft_refusal().c_str());
  else if (m.draft_pending())
    ImGui::TextColored(kPendingColour, "edited: Reset (Backspace) applies the changes");

  // Every section edits one copy; any change is emitted once, whole.
  SceneSpec scene = m.draft();
  bool changed = draw_targets(ctx, scene);
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  // The seed of the random initial state and perturbations; "new" draws one.
  changed |= section("Seed", ImGuiTreeNodeFlags_DefaultOpen, [&] {
    bool edited = edit_seed("seed", scene.seed);
    ImGui::SameLine();
    if (named_button(ctx.widgets, "editor/new-seed", "new")) {
      set_seed(scene, std::random_device{}());
      edited = true;
    }
    return edited;
  });
  changed |= section("Perturbations", 0, [&] { return edit_perturbations(ctx.widgets, scene.perturbations); });
  changed |= section("Chaser", 0, [&] { return edit_chaser(ctx.widgets, scene.chaser); });
  changed |= section("Camera", 0, [&] { return edit_camera(ctx.widgets, scene.camera); });
  changed |= section("Episode", 0, [&] { return edit_episode(ctx.widgets, scene.episode); });
  changed |= section("Lighting", 0, [&] {
    live_note();
    return edit_lighting(ctx.widgets, scene.lighting);
  });
  changed |= section("Sensors", 0, [&] {
    live_note();
    return edit_sensors(ctx.widgets, scene.sensors);
  });
  changed |= section("Orbit", 0, [&] { return edit_orbit(ctx.widgets, scene.orbit); });
  ImGui::PopItemWidth();
  if (changed) ctx.emit(ui::EditScene{scene});
}

void EditorPanel::draw_file(const PanelContext& ctx) {
  SceneSpec scene = ctx.model.draft();
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
  if (ImGui::InputText("name", &scene.name)) ctx.emit(ui::EditScene{scene});
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x);
  ImGui::InputTextWithHint("##scene-path", "scene file (JSON)", &scene_path_);
  ctx.widgets.mark("editor/scene-path");
  if (named_button(ctx.widgets, "editor/load", "Load") && !scene_path_.empty())
    ctx.emit(ui::LoadScene{scene_path_});
  ImGui::SameLine();
  if (named_button(ctx.widgets, "editor/save", "Save") && !scene_path_.empty())
    ctx.emit(ui::SaveScene{scene_path_});
  ImGui::SameLine();
  ImGui::BeginDisabled(!ctx.model.draft_pending());
  if (named_button(ctx.widgets, "editor/revert", "Revert edits")) ctx.emit(ui::RevertScene{});
  ImGui::EndDisabled();
  draw_history(ctx);
}

void EditorPanel::draw_history(const PanelContext& ctx) {
  // Undo, redo, and every edit so far: a click on one goes back (or forward) to it.
  const EditHistory& h = ctx.model.history();
  ImGui::BeginDisabled(!h.can_undo());
  if (named_button(ctx.widgets, "editor/undo", "Undo")) ctx.emit(ui::Undo{});
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!h.can_redo());
  if (named_button(ctx.widgets, "editor/redo", "Redo")) ctx.emit(ui::Redo{});
  ImGui::EndDisabled();
  ImGui::SameLine();
  const std::string title = "History (" + std::to_string(h.entries().size() - 1) + " edits)###history";
  if (!ImGui::TreeNode(title.c_str())) return;
  ctx.widgets.mark("editor/history");
  for (int i = static_cast<int>(h.entries().size()) - 1; i >= 0; --i) {
    const std::string label = std::to_string(i) + ": " + h.entries()[static_cast<std::size_t>(i)].label;
    // Entries after the current one are the undone edits, greyed until redone or replaced.
    if (i > h.current()) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (ImGui::Selectable(label.c_str(), i == h.current())) ctx.emit(ui::JumpToEdit{i});
    if (i > h.current()) ImGui::PopStyleColor();
    ctx.widgets.mark("editor/history-" + std::to_string(i));
  }
  ImGui::TreePop();
}

bool EditorPanel::draw_targets(const PanelContext& ctx, SceneSpec& scene) {
  bool changed = false;
  if (ImGui::CollapsingHeader("Targets", ImGuiTreeNodeFlags_DefaultOpen)) {
    // The list; the first target is the tracked one.
    const int selected = ctx.model.selection();
    for (int i = 0; i < static_cast<int>(scene.targets.size()); ++i) {
      const TargetSpec& t = scene.targets[i];
      const std::string label = std::to_string(i) + ": " + (t.model.empty() ? t.mesh_path : t.model) +
                                (i == 0 ? "  (tracked)" : "");
      if (ImGui::Selectable(label.c_str(), i == selected)) ctx.emit(ui::SelectTarget{i});
      ctx.widgets.mark("editor/target-" + std::to_string(i));
    }
    if (named_button(ctx.widgets, "editor/remove", "Remove selected")) {
      remove_target(scene, selected);
      changed = true;
    }
    const bool library_open = ImGui::TreeNode("Add from the library or a mesh");
    ctx.widgets.mark("editor/library");
    if (library_open) {
      library_.draw(ctx, scene);
      ImGui::TreePop();
    }
  }
  // The selected target's own fields.
  const int selected = ctx.model.selection();
  if (selected < static_cast<int>(scene.targets.size()))
    changed |= section("Selected target", ImGuiTreeNodeFlags_DefaultOpen,
                       [&] { return edit_target(ctx.widgets, scene.targets[selected]); });
  return changed;
}

}  // namespace avt
