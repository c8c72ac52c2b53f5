#include "app/studio/panels/library_browser.h"

#include <imgui_stdlib.h>

#include <set>

#include "app/studio/model/scene_edits.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

namespace {
constexpr float kThumbnailPx = 40;  // px, thumbnail side in the list
}

void LibraryBrowser::draw(const PanelContext& ctx, const SceneSpec& scene) {
  const std::vector<LibraryEntry>& entries = entries_;
  if (entries.empty()) ImGui::TextDisabled("no target library found (assets/targets)");
  std::set<std::string> categories;
  for (const LibraryEntry& e : entries) categories.insert(e.category);
  for (const std::string& category : categories) {
    const bool open = ImGui::TreeNode(category.c_str());
    ctx.widgets.mark("editor/library-" + category);
    if (!open) continue;
    for (const LibraryEntry& e : entries) {
      if (e.category != category) continue;
      // Thumbnail (once rendered), name and facts, and the button that adds it.
      const auto thumbnail = ctx.textures.thumbnails.find(e.name);
      if (thumbnail != ctx.textures.thumbnails.end())
        ImGui::Image(thumbnail->second.id, ImVec2(kThumbnailPx, kThumbnailPx));
      else
        ImGui::Dummy(ImVec2(kThumbnailPx, kThumbnailPx));
      ImGui::SameLine();
      ImGui::BeginGroup();
      ImGui::Text("%s (%s)", e.name.c_str(), e.split.c_str());
      ImGui::TextDisabled("%.1f m, %d triangles", e.size_m, e.triangles);
      ImGui::EndGroup();
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - 40);
      if (named_button(ctx.widgets, "editor/add-" + e.name, "Add")) {
        SceneSpec edited = scene;
        add_library_target(edited, e.name);
        ctx.emit(ui::EditScene{edited});
      }
    }
    ImGui::TreePop();
  }
  // Any mesh assimp reads, by path.
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80);
  ImGui::InputTextWithHint("##mesh-path", "mesh file (OBJ, STL, PLY, glTF...)", &mesh_path_);
  ctx.widgets.mark("editor/mesh-path");
  ImGui::SameLine();
  if (named_button(ctx.widgets, "editor/add-mesh", "Add mesh") && !mesh_path_.empty()) {
    SceneSpec edited = scene;
    add_mesh_target(edited, mesh_path_);
    ctx.emit(ui::EditScene{edited});
  }
}

}  // namespace avt
