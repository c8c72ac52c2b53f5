// The action-script reader (ScriptAgent, agents/manual/script_agent.h) on arbitrary bytes:
// a script or an InputError, and an accepted script's entries are sorted and in range.
#include <cstddef>
#include <cstdint>

#include "agents/manual/script_agent.h"
#include "engine/io/input_error.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = avt::fuzz::write_input(data, size, "actions.json");
  try {
    const avt::ScriptAgent agent(file);
    int previous = -1;
    for (const avt::ScriptEntry& e : agent.entries()) {
      if (e.from_step < previous || e.action < 0 || e.action > 10) __builtin_trap();
      previous = e.from_step;
    }
  } catch (const avt::InputError&) {
  }
  return 0;
}
