// The studio's UI-script reader (load_ui_script, app/studio/script/ui_script.h) on arbitrary
// bytes: a script or an InputError.
#include <cstddef>
#include <cstdint>

#include "app/studio/script/ui_script.h"
#include "engine/io/input_error.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = avt::fuzz::write_input(data, size, "ui.json");
  try {
    const avt::UiScript script = avt::load_ui_script(file);
    if (script.width_px <= 0 || script.height_px <= 0 || !(script.fps > 0)) __builtin_trap();
  } catch (const avt::InputError&) {
  }
  return 0;
}
