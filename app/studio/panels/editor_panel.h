#pragma once
// The scene editor: file (load, save, revert), undo, redo and the history of edits, the targets (select, add from the library or a
// mesh path, remove), the selected target, the seed, perturbations, chaser, camera and episode.
// It edits a copy of the model's draft and emits it whole; the next reset applies it.
#include <string>
#include <vector>

#include "app/studio/panels/layout.h"
#include "app/studio/panels/library_browser.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

class EditorPanel {
 public:
  explicit EditorPanel(std::vector<LibraryEntry> library) : library_(std::move(library)) {}
  void draw(const PanelContext& ctx, const PanelRect& rect);

 private:
  void draw_file(const PanelContext& ctx);
  void draw_history(const PanelContext& ctx);
  bool draw_targets(const PanelContext& ctx, SceneSpec& scene);

  LibraryBrowser library_;
  std::string scene_path_;     // text of the scene file field
  bool scene_path_set_ = false;  // filled from the model once
};

}  // namespace avt
