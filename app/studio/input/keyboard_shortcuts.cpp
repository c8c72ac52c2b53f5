#include "app/studio/input/keyboard_shortcuts.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <optional>

namespace avt {

namespace {

std::optional<ManualKey> teleop_key(int key) {
  switch (key) {
    case GLFW_KEY_W: return ManualKey::W;
    case GLFW_KEY_S: return ManualKey::S;
    case GLFW_KEY_A: return ManualKey::A;
    case GLFW_KEY_D: return ManualKey::D;
    case GLFW_KEY_R: return ManualKey::R;
    case GLFW_KEY_F: return ManualKey::F;
    case GLFW_KEY_Q: return ManualKey::Q;
    case GLFW_KEY_E: return ManualKey::E;
    case GLFW_KEY_Z: return ManualKey::Z;
    case GLFW_KEY_C: return ManualKey::C;
    default: return std::nullopt;
  }
}

std::optional<UiIntent> command_key(int key) {
  switch (key) {
    case GLFW_KEY_SPACE: return ui::TogglePlay{};
    case GLFW_KEY_RIGHT: return ui::StepOnce{};
    case GLFW_KEY_BACKSPACE: return ui::ResetEpisode{};
    case GLFW_KEY_F1: return ui::ToggleHelp{};
    case GLFW_KEY_F2: return ui::ToggleStudy{};
    case GLFW_KEY_F12: return ui::TakeScreenshot{};
    default: return std::nullopt;
  }
}

}  // namespace

void intents_from_keys(const std::vector<KeyEvent>& keys, bool typing, std::vector<UiIntent>& out) {
  for (const KeyEvent& k : keys) {
    // Ctrl+Z undoes, Ctrl+Shift+Z (or Ctrl+Y) redoes; with Ctrl held, Z is not a thrust.
    if (k.ctrl && (k.key == GLFW_KEY_Z || k.key == GLFW_KEY_Y)) {
      if (k.down && !typing) {
        if (k.key == GLFW_KEY_Y || k.shift)
          out.push_back(ui::Redo{});
        else
          out.push_back(ui::Undo{});
      }
      continue;
    }
    if (const auto manual = teleop_key(k.key)) {
      if (!typing || !k.down) out.push_back(ui::TeleopKey{*manual, k.down});
      continue;
    }
    if (typing || !k.down) continue;
    if (const auto intent = command_key(k.key)) out.push_back(*intent);
  }
}

}  // namespace avt
