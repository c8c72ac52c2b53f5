#pragma once
// Where the UI is drawn and where its input comes from: a GLFW window or an OSMesa buffer.
// The studio's frame loop, panels and renderer are the same for both (DESIGN.md: the Bullet
// examples' idea of one simulation under console and GUI); only this interface differs.
#include <opencv2/core.hpp>
#include <vector>

#include "app/studio/gl/ui_gl.h"

namespace avt {

// One key transition. Keys are GLFW key codes in both platforms (ImGui 1.86 indexes
// io.KeysDown by the platform's codes, and the offscreen platform adopts GLFW's).
struct KeyEvent {
  int key = 0;       // GLFW_KEY_*
  bool down = false; // pressed (true) or released (false)
  bool ctrl = false; // Ctrl held (Ctrl+Z undoes)
  bool shift = false;
};

// Input gathered for one UI frame, beyond what ImGui's io holds. Key transitions are kept as
// events because a quick tap (press and release within one poll) never shows in io.KeysDown.
struct FrameInput {
  std::vector<KeyEvent> keys;
};

class Platform {
 public:
  virtual ~Platform() = default;
  // The UI context's GL entry points, valid for the platform's lifetime.
  virtual const UiGl& gl() const = 0;
  // Polls input and prepares ImGui's io (display size, time step, mouse, keys) for a frame.
  // Returns false once the user has closed the window.
  virtual bool begin_frame(FrameInput& input) = 0;
  // Shows the frame just drawn (after any read-back of it).
  virtual void present() = 0;
  virtual cv::Size framebuffer_size() const = 0;
  virtual bool offscreen() const = 0;
};

}  // namespace avt
