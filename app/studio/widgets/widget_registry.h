#pragma once
// Named widgets: each frame, panels record where their interactive widgets were drawn under
// stable names ("controls/play", "agent/pbvs:kcf"), so UI scripts and end-to-end tests can
// click them by name, and the status file can tell a test where they are.
#include <map>
#include <optional>
#include <string>

namespace avt {

struct WidgetRect {
  float x = 0, y = 0;           // px, top-left corner in the window
  float width = 0, height = 0;  // px
  float centre_x() const { return x + width / 2; }
  float centre_y() const { return y + height / 2; }
};

class WidgetRegistry {
 public:
  // After a frame is drawn: makes it the one find() answers from, and starts a new one.
  void end_frame();
  // Records ImGui's last item under `name` (call right after the widget), if it is visible.
  void mark(const std::string& name);
  // Records a spot that is not an ImGui item (a target drawn in the observer view).
  void mark_rect(const std::string& name, const WidgetRect& rect) { current_[name] = rect; }
  // Where `name` was drawn in the last complete frame.
  std::optional<WidgetRect> find(const std::string& name) const;
  const std::map<std::string, WidgetRect>& widgets() const { return previous_; }
  // Comma-separated names of the last frame's widgets, for error messages.
  std::string names() const;

 private:
  std::map<std::string, WidgetRect> previous_;  // last complete frame
  std::map<std::string, WidgetRect> current_;   // frame being drawn
};

}  // namespace avt
