#pragma once
// On-screen teleoperation: one button per discrete action (held = thrusting), laid out as the
// keys are (W/S forward/back, A/D left/right, R/F up/down, Q/E/Z/C the diagonals).
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

class TeleopPanel {
 public:
  void draw(const PanelContext& ctx, const PanelRect& rect);

 private:
  int held_action_ = 0;  // action of the button held down now, 0 for none
};

}  // namespace avt
