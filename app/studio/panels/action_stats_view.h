#pragma once
// The Study panel's action statistics (app/common/action_statistics.h, the same counts
// `avt run` writes): the share of each action in the current episode, and since the studio
// started for a chosen agent, with each phase's decisions.
#include <string>

#include "app/studio/panels/panel_context.h"

namespace avt {

struct ActionStatsControls {
  std::string agent_spec;  // whose session histogram is shown; empty: the running agent
};

void draw_action_stats_view(const PanelContext& ctx, ActionStatsControls& controls, float width_px);

}  // namespace avt
