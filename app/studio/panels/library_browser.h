#pragma once
// The target library by category (asteroid, capsule, rocket, satellite, station), each model
// with its engine-rendered thumbnail and an Add button; and "load any mesh from a path".
#include <string>
#include <vector>

#include "app/studio/panels/panel_context.h"
#include "engine/io/target_library.h"

namespace avt {

class LibraryBrowser {
 public:
  // entries: the shipped library (empty when it is missing: only mesh paths are offered).
  explicit LibraryBrowser(std::vector<LibraryEntry> entries) : entries_(std::move(entries)) {}
  // Emits an EditScene intent with the target added to `scene`.
  void draw(const PanelContext& ctx, const SceneSpec& scene);

 private:
  std::vector<LibraryEntry> entries_;
  std::string mesh_path_;  // text of the "load mesh" field
};

}  // namespace avt
