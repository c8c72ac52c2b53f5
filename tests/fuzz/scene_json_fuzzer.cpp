// The scene reader (load_scene, engine/scene/scene_json.h) on arbitrary bytes: it may accept
// the file or raise InputError, nothing else. An accepted scene must survive a save and reload.
#include <cstddef>
#include <cstdint>

#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"
#include "tests/fuzz/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = avt::fuzz::write_input(data, size, "scene.json");
  try {
    const avt::SceneSpec scene = avt::load_scene(file);
    // What the studio does with an accepted scene: write it, and read it back the same.
    const nlohmann::json saved = avt::scene_to_json(scene);
    if (avt::scene_to_json(avt::scene_from_json(saved, "saved")) != saved) __builtin_trap();
  } catch (const avt::InputError&) {
  }
  return 0;
}
