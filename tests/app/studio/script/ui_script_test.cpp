// UI scripts: bad scripts are refused with the file and field named; a scripted click,
// key tap and drag reach ImGui exactly as a user's input would.
#include "app/studio/script/ui_script.h"

#include <gtest/gtest.h>
#include <imgui.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "app/studio/script/script_player.h"
#include "app/studio/widgets/named_widgets.h"
#include "engine/io/input_error.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace avt {
namespace {

std::filesystem::path write_script(const std::string& name, const std::string& text) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / (std::to_string(getpid()) + "-" + name);
  std::ofstream(path) << text;
  return path;
}

std::string refusal(const std::string& text) {
  try {
    load_ui_script(write_script("avt_bad_ui_script.json", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(UiScript, ReadsEveryActionKind) {
  const UiScript s = load_ui_script(write_script("avt_ui_script.json", R"({
    "width_px": 800, "height_px": 600, "fps": 20,
    "actions": [{"wait_frames": 3}, {"sync": true}, {"click": "controls/play"}, {"key": "space", "repeat": 2},
                {"key_down": "w"}, {"key_up": "w"}, {"type": "abc"}, {"drag": "observer/view", "dx_px": 10, "dy_px": -4,
                "button": "right", "frames": 5}, {"scroll": "observer/view", "steps": -2},
                {"screenshot": "a.png"}, {"quit": true}]})"));
  EXPECT_EQ(s.width_px, 800);
  EXPECT_EQ(s.fps, 20);
  ASSERT_EQ(s.actions.size(), 11u);
  EXPECT_EQ(s.actions[3].key, GLFW_KEY_SPACE);
  EXPECT_EQ(s.actions[3].repeat, 2);
  EXPECT_EQ(s.actions[6].text, "abc");
  EXPECT_EQ(s.actions[7].button, 1);
  EXPECT_EQ(s.actions[7].frames, 5);
  EXPECT_EQ(s.actions[8].wheel_steps, -2);
  EXPECT_EQ(s.actions[9].file, "a.png");
}

TEST(UiScript, BadScriptsNameTheFieldAndTheChoices) {
  EXPECT_NE(refusal(R"({"actions": [{"key": "hyper"}]})").find("$.actions[0].key: unknown key \"hyper\""),
            std::string::npos);
  EXPECT_NE(refusal(R"({"actions": [{"wave": 1}]})").find("$.actions[0]: needs one action key"), std::string::npos);
  EXPECT_NE(refusal(R"({"actions": [{"click": "a", "twice": true}]})").find("twice"), std::string::npos);
  EXPECT_NE(refusal(R"({"width_px": 801})").find("even"), std::string::npos);
  EXPECT_NE(refusal(R"({"actions": [{"screenshot": "../x.png"}]})").find("inside --out"), std::string::npos);
  EXPECT_NE(refusal("{").find("malformed JSON"), std::string::npos);
}

// A headless ImGui frame loop with one named button, for the player.
class ScriptedFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(400, 300);
    io.DeltaTime = 1.0f / 30;
    unsigned char* pixels;
    int w, h;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // Runs one frame with the player's input; true when the button fired.
  bool frame(ScriptPlayer& player, FrameInput& input) {
    input.keys.clear();
    player.inject(ImGui::GetIO(), input, widgets, ScriptSync{});
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::Begin("test");
    const bool clicked = named_button(widgets, "test/button", "Press me");
    ImGui::End();
    widgets.end_frame();
    ImGui::Render();
    return clicked;
  }

  WidgetRegistry widgets;
};

TEST_F(ScriptedFrames, ClickPressesTheNamedButtonOnce) {
  ScriptPlayer player(load_ui_script(write_script("avt_click.json", R"({"actions": [{"click": "test/button"}]})")));
  FrameInput input;
  int clicks = 0;
  for (int i = 0; i < 8 && !player.finished(); ++i) clicks += frame(player, input);
  frame(player, input);
  EXPECT_TRUE(player.finished());
  EXPECT_EQ(clicks, 1);
}

TEST_F(ScriptedFrames, UnknownWidgetFailsWithTheKnownNames) {
  ScriptPlayer player(load_ui_script(write_script("avt_click_missing.json", R"({"actions": [{"click": "nope"}]})")));
  FrameInput input;
  try {
    for (int i = 0; i < 100; ++i) frame(player, input);
    FAIL() << "no error for a missing widget";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no widget named \"nope\" (widgets: test/button)"), std::string::npos);
  }
}

TEST_F(ScriptedFrames, KeyTapIsOneDownAndOneUpEvent) {
  ScriptPlayer player(load_ui_script(write_script("avt_key.json", R"({"actions": [{"key": "f1"}]})")));
  FrameInput input;
  std::vector<KeyEvent> seen;
  for (int i = 0; i < 4; ++i) {
    frame(player, input);
    seen.insert(seen.end(), input.keys.begin(), input.keys.end());
  }
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_EQ(seen[0].key, GLFW_KEY_F1);
  EXPECT_TRUE(seen[0].down);
  EXPECT_FALSE(seen[1].down);
}

TEST_F(ScriptedFrames, DragMovesTheMouseByTheScriptedAmountWithTheButtonHeld) {
  ScriptPlayer player(load_ui_script(
      write_script("avt_drag.json", R"({"actions": [{"drag": "test/button", "dx_px": 40, "dy_px": 20, "frames": 4}]})")));
  FrameInput input;
  frame(player, input);  // the widget is registered
  frame(player, input);  // hover
  const ImVec2 start = ImGui::GetIO().MousePos;
  for (int i = 0; i < 5; ++i) frame(player, input);  // press, move x4
  EXPECT_TRUE(ImGui::GetIO().MouseDown[0]);
  EXPECT_FLOAT_EQ(ImGui::GetIO().MousePos.x - start.x, 40);
  EXPECT_FLOAT_EQ(ImGui::GetIO().MousePos.y - start.y, 20);
  frame(player, input);  // release
  EXPECT_FALSE(ImGui::GetIO().MouseDown[0]);
  frame(player, input);  // the mouse rests a frame
  EXPECT_TRUE(player.finished());
}

}  // namespace
}  // namespace avt
