#pragma once
// UI scripts for the offscreen mode (and demos in a window): a window size and a list of
// UI actions replayed frame by frame. Documented in docs/studio.md; example:
//   {"width_px": 1600, "height_px": 900, "fps": 30,
//    "actions": [{"wait_frames": 10}, {"click": "controls/play"}, {"key_down": "w"},
//                {"wait_frames": 20}, {"key_up": "w"}, {"click": "editor/scene-path"},
//                {"type": "scenes/examples/default.json"}, {"sync": true},
//                {"screenshot": "studio.png"}]}
// A drag in parts, so that other actions (keys, steps) happen while the button is held:
//   {"press": "observer/target-0", "ctrl": true}, {"move": true, "dx_px": 30, "frames": 5},
//   {"key": "right", "repeat": 5}, {"release": true}
// A click or drag may say where on its widget ("at_x", "at_y": shares of its width and height,
// 0.5 each by default) and hold a modifier ("ctrl": true, "shift": true).
#include <filesystem>
#include <string>
#include <vector>

namespace avt {

struct ScriptAction {
  enum class Kind { WaitFrames, Sync, Click, Key, KeyDown, KeyUp, Type, Drag, Press, Move, Release, Scroll, Screenshot, Quit };
  Kind kind = Kind::WaitFrames;
  int frames = 1;          // frames: to wait, or over which a drag moves
  std::string widget;      // click, drag, scroll: the widget's script name
  int key = 0;             // key, key_down, key_up: GLFW key code
  int button = 0;          // drag: 0 left, 1 right, 2 middle
  float dx_px = 0;         // drag: px moved right
  float dy_px = 0;         // drag: px moved down
  float wheel_steps = 0;   // scroll: wheel steps (positive zooms in)
  float at_x = 0.5f;       // click, drag: where on the widget, as a share of its width from the left
  float at_y = 0.5f;       //   and of its height from the top
  bool ctrl = false;       // click, drag: with Ctrl held
  bool shift = false;      // click, drag: with Shift held
  int repeat = 1;          // key: how many taps
  std::string text;        // type: characters typed into the focused text field
  std::string file;        // screenshot: PNG name inside the output folder
  std::string json_path;   // "$.actions[3]", for messages
};

struct UiScript {
  std::filesystem::path file;
  int width_px = 1600;    // px, window size
  int height_px = 900;    // px
  double fps = 30;        // frames per second of UI time (offscreen time step and video rate)
  std::vector<ScriptAction> actions;
};

// Reads and validates a script; every mistake throws InputError naming the file and field.
UiScript load_ui_script(const std::filesystem::path& file);

}  // namespace avt
