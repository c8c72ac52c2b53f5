#pragma once
// Names of the keys a UI script may press ("space", "right", "f1", "w", ...), as GLFW key
// codes, the key space both platforms share.
#include <optional>
#include <string>

struct ImGuiIO;

namespace avt {

// nullopt for an unknown name. Names are lower case: letters, digits, "space", "enter",
// "escape", "tab", "backspace", "delete", "left", "right", "up", "down", "f1".."f12".
std::optional<int> key_from_name(const std::string& name);
// Comma-separated list of the accepted names, for error messages.
std::string key_names_help();
// ImGui 1.86 reads navigation and text-editing keys through io.KeyMap: GLFW's codes, as
// imgui_impl_glfw sets them, for platforms that feed io.KeysDown themselves.
void map_imgui_keys_to_glfw(ImGuiIO& io);

}  // namespace avt
