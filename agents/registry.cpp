#include "agents/registry.h"

#include "agents/idle/idle_agent.h"
#include "agents/manual/script_agent.h"
#include "agents/random/random_agent.h"
#include "engine/io/input_error.h"

namespace avt {

std::string agent_specs_help() { return "idle, random, script:FILE"; }

std::unique_ptr<Agent> make_agent(const std::string& spec) {
  if (spec == "idle") return std::make_unique<IdleAgent>();
  if (spec == "random") return std::make_unique<RandomAgent>();
  const std::string script_prefix = "script:";
  if (spec.rfind(script_prefix, 0) == 0) return std::make_unique<ScriptAgent>(spec.substr(script_prefix.size()));
  throw InputError("command line", "--agent", "unknown agent \"" + spec + "\" (valid: " + agent_specs_help() + ")");
}

}  // namespace avt
