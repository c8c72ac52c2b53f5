#pragma once
// The agent switcher (every spec the registry offers, live, without restarting) and the agent's
// telemetry: Q-values as bars (DQN), tracker box, estimate and PID terms (PBVS, oracle).
#include <map>
#include <string>
#include <vector>

#include "app/studio/model/agent_choices.h"
#include "app/studio/panels/layout.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

class AgentPanel {
 public:
  // registry_help: agent_specs_help() of agents/registry.h.
  explicit AgentPanel(const std::string& registry_help);
  void draw(const PanelContext& ctx, const PanelRect& rect);

 private:
  void draw_switcher(const PanelContext& ctx);

  std::vector<AgentChoice> choices_;
  std::map<std::string, std::string> arguments_;  // text typed for specs that take one (dqn:PATH)
};

}  // namespace avt
