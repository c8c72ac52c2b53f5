#include "agents/registry.h"

#include "agents/dqn/dqn_agent.h"
#include "agents/idle/idle_agent.h"
#include "agents/manual/manual_agent.h"
#include "agents/manual/script_agent.h"
#include "agents/oracle/discrete_oracle_agent.h"
#include "agents/oracle/oracle_agent.h"
#include "agents/pbvs/pbvs_agent.h"
#include "agents/random/random_agent.h"
#include "agents/rtd3/rtd3_agent.h"
#include "engine/io/input_error.h"

namespace avt {

std::string agent_specs_help() {
  return "idle, random, script:FILE, manual, pbvs:kcf, pbvs:csrt, pbvs:mosse, pbvs:mil, "
         "oracle (upper bound: reads ground truth), oracle:discrete (upper bound of the 11 actions: "
         "the one-step best on the true state), dqn:PATH (a file written by avt train; dqn:A+B+... or dqn:ENSEMBLE.json acts on the files' mean Q values), "
         "rtd3:PATH (a recurrent continuous actor written by avt train --learner rtd3; velocity actuation)";
}

std::unique_ptr<Agent> make_agent(const std::string& spec) {
  // Specs without an argument.
  if (spec == "idle") return std::make_unique<IdleAgent>();
  if (spec == "random") return std::make_unique<RandomAgent>();
  if (spec == "manual") return std::make_unique<ManualAgent>();
  if (spec == "oracle") return std::make_unique<OracleAgent>();
  if (spec == "oracle:discrete") return std::make_unique<DiscreteOracleAgent>();

  // Specs of the form kind:ARGUMENT.
  const std::string script_prefix = "script:";
  if (spec.rfind(script_prefix, 0) == 0) return std::make_unique<ScriptAgent>(spec.substr(script_prefix.size()));
  const std::string pbvs_prefix = "pbvs:";
  if (spec.rfind(pbvs_prefix, 0) == 0)
    if (const std::optional<TrackerKind> kind = tracker_kind_from_name(spec.substr(pbvs_prefix.size())))
      return std::make_unique<PbvsAgent>(*kind);
  const std::string dqn_prefix = "dqn:";
  if (spec.rfind(dqn_prefix, 0) == 0 && spec.size() > dqn_prefix.size())
    return std::make_unique<DqnAgent>(QEnsemble::member_files_of(spec.substr(dqn_prefix.size())));
  const std::string rtd3_prefix = "rtd3:";
  if (spec.rfind(rtd3_prefix, 0) == 0 && spec.size() > rtd3_prefix.size())
    return std::make_unique<Rtd3Agent>(spec.substr(rtd3_prefix.size()));

  throw InputError("command line", "--agent", "unknown agent \"" + spec + "\" (valid: " + agent_specs_help() + ")");
}

}  // namespace avt
