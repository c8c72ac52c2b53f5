#include "agents/manual/script_agent.h"

#include <algorithm>
#include <fstream>

#include "engine/env/action_set.h"
#include "engine/io/input_error.h"
#include "engine/io/json_reader.h"

namespace avt {

ScriptAgent::ScriptAgent(const std::filesystem::path& file) {
  const std::string label = file.string();
  if (label.empty()) throw InputError("command line", "--agent", "script: needs a file, as in script:FILE");
  const nlohmann::json document = read_json_file(file, "action script");
  JsonReader root(document, label, "$");
  for (const auto& [element, path] : root.array("actions")) {
    JsonReader entry_reader(*element, label, path);
    ScriptEntry entry;
    entry_reader.integer("from_step", entry.from_step, 0, 100000000);
    // Either a discrete action or a continuous one, "u".
    if (element->contains("u")) {
      Eigen::Vector3d u;
      entry_reader.vec3("u", u, -1.0, 1.0);
      entry.u = u;
      if (element->contains("action")) throw InputError(label, path + ".action", "cannot be given with \"u\"");
    } else {
      entry_reader.integer("action", entry.action, 0, kActionCount - 1);
    }
    entry_reader.reject_unknown_keys();
    entries_.push_back(entry);
  }
  root.reject_unknown_keys();
  if (entries_.empty()) throw InputError(label, "$.actions", "needs at least one entry");
  std::stable_sort(entries_.begin(), entries_.end(),
                   [](const ScriptEntry& a, const ScriptEntry& b) { return a.from_step < b.from_step; });
}

ChaserCommand ScriptAgent::act(const Observation& observation) {
  // The last entry whose from_step has been reached; action 0 before the first one.
  const ScriptEntry* current = nullptr;
  for (const ScriptEntry& entry : entries_)
    if (entry.from_step <= observation.step) current = &entry;
  if (current && current->u) return command_from_continuous(*current->u, chaser_);
  return command_from_action(current ? current->action : 0, chaser_);
}

}  // namespace avt
