#pragma once
// Maps an agent spec string ("idle", "random", "script:FILE", ...) to an agent.
#include <memory>
#include <string>

#include "agents/agent.h"

namespace avt {

// Throws InputError (exit code 2) listing the valid specs when `spec` is unknown.
std::unique_ptr<Agent> make_agent(const std::string& spec);
// The specs make_agent accepts, for help texts and error messages.
std::string agent_specs_help();

}  // namespace avt
