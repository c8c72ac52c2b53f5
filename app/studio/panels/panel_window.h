#pragma once
// One fixed ImGui window per panel (RAII: Begin in the constructor, End in the destructor,
// as ImGui requires even when the window is collapsed or clipped).
#include "app/studio/panels/layout.h"

namespace avt {

class PanelWindow {
 public:
  PanelWindow(const char* title, const PanelRect& rect, int extra_flags = 0);
  ~PanelWindow();
  PanelWindow(const PanelWindow&) = delete;
  PanelWindow& operator=(const PanelWindow&) = delete;
  // False when nothing of the window needs drawing.
  bool visible() const { return visible_; }

 private:
  bool visible_;
};

}  // namespace avt
