#pragma once
// The studio's keys, turned into intents: Space play/pause, Right single step, Backspace reset
// (as MuJoCo's simulate), F1 help, F2 study, F12 screenshot, Ctrl+Z undo, Ctrl+Shift+Z (Ctrl+Y) redo, and the teleoperation keys of
// agents/manual/manual_agent.h (press and release, so a held key keeps thrusting).
#include <vector>

#include "app/studio/model/ui_intent.h"
#include "app/studio/platform/platform.h"

namespace avt {

// `typing`: a text field has the keyboard (ImGui's WantTextInput); presses then go to the
// field, but teleop releases still pass so that no key stays held.
void intents_from_keys(const std::vector<KeyEvent>& keys, bool typing, std::vector<UiIntent>& out);

}  // namespace avt
