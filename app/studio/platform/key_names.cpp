#include "app/studio/platform/key_names.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <map>

namespace avt {

namespace {

const std::map<std::string, int>& named_keys() {
  static const std::map<std::string, int> keys = [] {
    std::map<std::string, int> k = {
        {"space", GLFW_KEY_SPACE},   {"enter", GLFW_KEY_ENTER},         {"escape", GLFW_KEY_ESCAPE},
        {"tab", GLFW_KEY_TAB},       {"backspace", GLFW_KEY_BACKSPACE}, {"delete", GLFW_KEY_DELETE},
        {"left", GLFW_KEY_LEFT},     {"right", GLFW_KEY_RIGHT},         {"up", GLFW_KEY_UP},
        {"down", GLFW_KEY_DOWN},
    };
    // Letters and digits share GLFW's ASCII codes; function keys are consecutive.
    for (char c = 'a'; c <= 'z'; ++c) k[std::string(1, c)] = GLFW_KEY_A + (c - 'a');
    for (char c = '0'; c <= '9'; ++c) k[std::string(1, c)] = GLFW_KEY_0 + (c - '0');
    for (int f = 1; f <= 12; ++f) k["f" + std::to_string(f)] = GLFW_KEY_F1 + (f - 1);
    return k;
  }();
  return keys;
}

}  // namespace

std::optional<int> key_from_name(const std::string& name) {
  const auto found = named_keys().find(name);
  if (found == named_keys().end()) return std::nullopt;
  return found->second;
}

std::string key_names_help() { return "a..z, 0..9, f1..f12, space, enter, escape, tab, backspace, delete, left, right, up, down"; }

void map_imgui_keys_to_glfw(ImGuiIO& io) {
  io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
  io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
  io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
  io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
  io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
  io.KeyMap[ImGuiKey_PageUp] = GLFW_KEY_PAGE_UP;
  io.KeyMap[ImGuiKey_PageDown] = GLFW_KEY_PAGE_DOWN;
  io.KeyMap[ImGuiKey_Home] = GLFW_KEY_HOME;
  io.KeyMap[ImGuiKey_End] = GLFW_KEY_END;
  io.KeyMap[ImGuiKey_Insert] = GLFW_KEY_INSERT;
  io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
  io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
  io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
  io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
  io.KeyMap[ImGuiKey_KeyPadEnter] = GLFW_KEY_KP_ENTER;
  io.KeyMap[ImGuiKey_A] = GLFW_KEY_A;
  io.KeyMap[ImGuiKey_C] = GLFW_KEY_C;
  io.KeyMap[ImGuiKey_V] = GLFW_KEY_V;
  io.KeyMap[ImGuiKey_X] = GLFW_KEY_X;
  io.KeyMap[ImGuiKey_Y] = GLFW_KEY_Y;
  io.KeyMap[ImGuiKey_Z] = GLFW_KEY_Z;
}

}  // namespace avt
