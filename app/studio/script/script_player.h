#pragma once
// Replays a UI script as input, frame by frame: before each frame it moves the mouse, presses
// buttons and keys in ImGui's io (and as key events), exactly as a user's input would arrive,
// so scripted runs exercise the same panels and intents as a person at the window.
#include <imgui.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <vector>

#include "app/studio/platform/platform.h"
#include "app/studio/script/ui_script.h"
#include "app/studio/widgets/widget_registry.h"

namespace avt {

// Where the simulation is, for the "sync" action.
struct ScriptSync {
  std::uint64_t commands_sent = 0;   // commands the UI has sent
  std::uint64_t commands_shown = 0;  // commands applied in the snapshot the last frame drew
  bool study_busy = false;           // the Study panel's background job is still running
};

class ScriptPlayer {
 public:
  explicit ScriptPlayer(UiScript script);

  // Sets this frame's scripted input (call after the platform's begin_frame, before
  // ImGui::NewFrame). Throws InputError for a widget that does not exist.
  void inject(ImGuiIO& io, FrameInput& input, const WidgetRegistry& widgets, const ScriptSync& sync);
  // Screenshot files (names inside the output folder) to write after this frame.
  std::vector<std::string> take_screenshots();
  bool finished() const { return next_ >= script_.actions.size(); }
  const UiScript& script() const { return script_; }

 private:
  // Advances the current action by one frame; true when it is done.
  bool run(const ScriptAction& a, ImGuiIO& io, FrameInput& input, const WidgetRegistry& widgets,
           const ScriptSync& sync);
  // Moves the mouse onto the action's widget; true from the frame after it got there.
  bool hover(const ScriptAction& a, const WidgetRegistry& widgets);
  // Where on the widget the action points (at_x, at_y).
  static ImVec2 point_on(const ScriptAction& a, const WidgetRect& rect);

  UiScript script_;
  std::size_t next_ = 0;      // index of the action in progress
  int phase_ = 0;             // frames spent on it so far
  int hover_frame_ = -1;      // phase at which the mouse reached the action's widget, -1 not yet
  int rehovers_ = 0;          // times this action's mouse followed its widget to a new place
  ImVec2 mouse_{-1, -1};      // px, scripted mouse position (negative: outside)
  bool mouse_down_[3] = {};   // left, right, middle
  std::set<int> keys_down_;   // GLFW codes held by key_down
  std::vector<std::string> screenshots_;
};

}  // namespace avt
