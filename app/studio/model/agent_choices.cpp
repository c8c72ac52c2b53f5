#include "app/studio/model/agent_choices.h"

#include <cctype>
#include <sstream>

namespace avt {

namespace {
// "oracle (upper bound: reads ground truth)" -> "oracle".
std::string first_word(const std::string& entry) {
  const std::size_t begin = entry.find_first_not_of(' ');
  if (begin == std::string::npos) return "";
  return entry.substr(begin, entry.find(' ', begin) - begin);
}

bool all_upper(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isupper(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}
}  // namespace

std::vector<AgentChoice> agent_choices(const std::string& registry_help) {
  std::vector<AgentChoice> choices;
  std::stringstream entries(registry_help);
  for (std::string entry; std::getline(entries, entry, ',');) {
    const std::string spec = first_word(entry);
    if (spec.empty()) continue;
    AgentChoice choice{spec, entry.substr(entry.find_first_not_of(' ')), ""};
    // "kind:ARGUMENT" in capitals is a spec that takes a user-supplied argument.
    const std::size_t colon = spec.find(':');
    if (colon != std::string::npos && all_upper(spec.substr(colon + 1))) {
      choice.argument = spec.substr(colon + 1);
      choice.spec = spec.substr(0, colon + 1);
    }
    choices.push_back(choice);
  }
  return choices;
}

}  // namespace avt
