#include "app/studio/script/script_player.h"

#include <cmath>

#include "engine/io/input_error.h"

namespace avt {

namespace {
constexpr int kWidgetWaitFrames = 30;  // frames to wait for a widget to appear before failing
constexpr int kMaxRehovers = 10;       // times the mouse follows a widget that moved before pressing
}

ScriptPlayer::ScriptPlayer(UiScript script) : script_(std::move(script)) {}

std::vector<std::string> ScriptPlayer::take_screenshots() { return std::exchange(screenshots_, {}); }

ImVec2 ScriptPlayer::point_on(const ScriptAction& a, const WidgetRect& rect) {
  return ImVec2(rect.x + a.at_x * rect.width, rect.y + a.at_y * rect.height);
}

bool ScriptPlayer::hover(const ScriptAction& a, const WidgetRegistry& widgets) {
  if (hover_frame_ >= 0) {
    // Just before pressing: the widget may have moved since it was hovered (the edit of the
    // action before added a line above it), so the mouse follows it and hovers another frame.
    if (phase_ == hover_frame_ + 1 && rehovers_ < kMaxRehovers) {
      const std::optional<WidgetRect> now = widgets.find(a.widget);
      if (now) {
        const ImVec2 p = point_on(a, *now);
        if (std::abs(p.x - mouse_.x) > 0.5f || std::abs(p.y - mouse_.y) > 0.5f) {
          mouse_ = p;
          hover_frame_ = phase_;
          ++rehovers_;
          return false;
        }
      }
    }
    return phase_ > hover_frame_;
  }
  const std::optional<WidgetRect> rect = widgets.find(a.widget);
  if (!rect) {
    // Panels draw their widgets from the first frame on; a little patience covers start-up.
    if (phase_ < kWidgetWaitFrames) return false;
    throw InputError(script_.file.string(), a.json_path,
                     "no widget named \"" + a.widget + "\" (widgets: " + widgets.names() + ")");
  }
  mouse_ = point_on(a, *rect);
  rehovers_ = 0;
  hover_frame_ = phase_;
  return false;
}

void ScriptPlayer::inject(ImGuiIO& io, FrameInput& input, const WidgetRegistry& widgets, const ScriptSync& sync) {
  // Actions that take no frame (key_up after key_down, ...) run back to back.
  while (next_ < script_.actions.size()) {
    if (!run(script_.actions[next_], io, input, widgets, sync)) break;
    ++next_;
    phase_ = 0;
    hover_frame_ = -1;
  }
  // The scripted state holds from frame to frame, as a real mouse and keyboard would.
  if (mouse_.x >= 0) io.MousePos = mouse_;
  // A click's or drag's modifiers are held for the whole action, as a hand holds Ctrl, and
  // released after it.
  const bool acting = next_ < script_.actions.size();
  io.KeyCtrl = acting && script_.actions[next_].ctrl;
  io.KeyShift = acting && script_.actions[next_].shift;
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = mouse_down_[b];
  for (int key : keys_down_) io.KeysDown[key] = true;
}

bool ScriptPlayer::run(const ScriptAction& a, ImGuiIO& io, FrameInput& input, const WidgetRegistry& widgets,
                       const ScriptSync& sync) {
  using Kind = ScriptAction::Kind;
  // Widget actions start by hovering their widget for a frame, as a hand on a mouse would.
  const bool on_widget = a.kind == Kind::Click || a.kind == Kind::Drag || a.kind == Kind::Press || a.kind == Kind::Scroll;
  if (on_widget && !hover(a, widgets)) {
    ++phase_;
    return false;
  }
  const int step = phase_++ - (on_widget ? hover_frame_ + 1 : 0);  // frames since hovering began
  switch (a.kind) {
    case Kind::WaitFrames:
      return step >= a.frames;
    case Kind::Sync:
      // Done once a frame has been drawn from a snapshot that applied every command sent,
      // and the Study panel's background job (if any) has finished and been shown.
      return sync.commands_shown >= sync.commands_sent && !sync.study_busy;
    case Kind::Click:
      // Press on one frame, release on the next (ImGui buttons fire on release, over the
      // button: so the next action may move the mouse only a frame later).
      mouse_down_[0] = step == 0;
      return step == 2;
    case Kind::Key: {
      // Each tap: down on one frame, up on the next.
      const bool down = step % 2 == 0;
      input.keys.push_back({a.key, down, a.ctrl, a.shift});
      io.KeysDown[a.key] = down;
      return !down && step + 1 >= 2 * a.repeat;
    }
    case Kind::KeyDown:
      input.keys.push_back({a.key, true, a.ctrl, a.shift});
      keys_down_.insert(a.key);
      return true;
    case Kind::KeyUp:
      input.keys.push_back({a.key, false});
      keys_down_.erase(a.key);
      io.KeysDown[a.key] = false;
      return true;
    case Kind::Type:
      // ImGui queues the characters for the text field that has the keyboard.
      for (const char c : a.text) io.AddInputCharacter(static_cast<unsigned char>(c));
      return true;
    case Kind::Drag:
      // Press, move a.frames times, release.
      if (step == 0) {
        mouse_down_[a.button] = true;
        return false;
      }
      if (step <= a.frames) {
        mouse_.x += a.dx_px / a.frames;
        mouse_.y += a.dy_px / a.frames;
        return false;
      }
      // Release where the drag ended; the next action starts a frame later.
      mouse_down_[a.button] = false;
      return step > a.frames + 1;
    case Kind::Press:
      // Down on the widget, and held through the actions that follow until a release.
      mouse_down_[a.button] = true;
      return step >= 1;
    case Kind::Move:
      if (step < a.frames) {
        mouse_.x += a.dx_px / a.frames;
        mouse_.y += a.dy_px / a.frames;
        return false;
      }
      return true;
    case Kind::Release:
      for (bool& down : mouse_down_) down = false;
      return step >= 1;
    case Kind::Scroll:
      io.MouseWheel += a.wheel_steps;
      return true;
    case Kind::Screenshot:
      screenshots_.push_back(a.file);
      return true;
    case Kind::Quit:
      next_ = script_.actions.size();
      return false;
  }
  return true;
}

}  // namespace avt
