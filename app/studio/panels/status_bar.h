#pragma once
// The bottom bar: step, simulated time, steps/s, episode return, the session's running
// AEL/AER, UI frames/s, and the latest message (errors in red).
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

void draw_status_bar(const PanelContext& ctx, const PanelRect& rect);

}  // namespace avt
