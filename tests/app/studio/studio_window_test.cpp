// `avt studio` in a real window, end to end: an X server of its own (Xvfb), the studio's GLFW
// window, and xdotool as the user. Space starts the simulation, a held W thrusts the chaser
// forward, a click on the agent panel switches to PBVS, and F12 takes a screenshot; each effect
// is read back from --status-file and from the screenshot. Skipped only when Xvfb or xdotool
// is not installed (scripts/setup.sh installs both).
#include <gtest/gtest.h>

#include <Eigen/Core>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "app/studio/panels/layout.h"
#include "tests/app/studio/child_process.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

// Under LeakSanitizer, the studio's window process preloads Mesa's DRI driver. libGLX_mesa
// dlopens it and closes it when the window goes; two 56-byte blocks it still points to from
// its globals then look leaked from an "<unknown module>" (no suppression can name it). Kept
// loaded, the driver's globals still reach them and nothing is reported: they are not leaks.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AVT_TEST_ASAN 1
#endif
#endif
#if defined(AVT_TEST_ASAN) || defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
const char* const kMesaDriDriver = "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so";

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";
const fs::path kScene = fs::path(AVT_SOURCE_DIR) / "tests/testdata/studio/scene.json";
constexpr int kWidthPx = 1280;
constexpr int kHeightPx = 720;
using Clock = std::chrono::steady_clock;

// An X server on a display number it picks itself (-displayfd), for this test only.
class XServer {
 public:
  explicit XServer(const fs::path& dir) {
    const fs::path number_file = dir / "display.txt";
    // -displayfd writes the chosen number to a file descriptor: here, a file via the shell.
    server_.emplace("/bin/sh",
                    std::vector<std::string>{"-c", "exec Xvfb -displayfd 3 -screen 0 " + std::to_string(kWidthPx) +
                                                       "x" + std::to_string(kHeightPx) + "x24 -nolisten tcp 3>" +
                                                       number_file.string()},
                    dir / "xvfb");
    const auto deadline = Clock::now() + std::chrono::seconds(20);
    while (Clock::now() < deadline) {
      const std::string number = testing::read_text(number_file);
      if (!number.empty() && number.back() == '\n') {
        display_ = ":" + number.substr(0, number.size() - 1);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  // SIGTERM lets Xvfb remove its lock file and socket.
  ~XServer() {
    if (!server_) return;
    server_->signal(SIGTERM);
    server_->wait(10);
  }
  XServer(const XServer&) = delete;
  XServer& operator=(const XServer&) = delete;
  const std::string& display() const { return display_; }

 private:
  std::optional<testing::ChildProcess> server_;
  std::string display_;
};

class StudioWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::find_program("Xvfb").empty()) GTEST_SKIP() << "Xvfb is not installed (scripts/setup.sh)";
    xdotool_ = testing::find_program("xdotool");
    if (xdotool_.empty()) GTEST_SKIP() << "xdotool is not installed (scripts/setup.sh)";
    dir_ = fs::temp_directory_path() / ("avt_studio_window_test-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    x_.emplace(dir_);
    ASSERT_FALSE(x_->display().empty()) << "Xvfb did not start";
  }

  void TearDown() override {
    // The X server goes first; outputs stay for inspection when something failed.
    x_.reset();
    if (!HasFailure() && !dir_.empty()) fs::remove_all(dir_);
  }

  // The recovery file goes to the test's folder, never to the user's state folder.
  std::vector<std::pair<std::string, std::string>> env() const {
    std::vector<std::pair<std::string, std::string>> vars = {{"DISPLAY", x_->display()},
                                                             {"AVT_STUDIO_RECOVERY", recovery_file().string()}};
    if (kSanitized && fs::exists(kMesaDriDriver)) vars.emplace_back("LD_PRELOAD", kMesaDriDriver);
    return vars;
  }
  fs::path recovery_file() const { return dir_ / "recovery.json"; }

  testing::ChildProcess start_studio(const std::string& name) {
    fs::remove(dir_ / "status.json");
    return testing::ChildProcess(kAvt,
                                 {"studio", kScene.string(), "--status-file", (dir_ / "status.json").string(), "--out",
                                  (dir_ / "out").string(), "--width", std::to_string(kWidthPx), "--height",
                                  std::to_string(kHeightPx)},
                                 dir_ / name, env());
  }

  // The studio's window, focused so that the keyboard goes to it (there is no window manager).
  std::string focus_window() {
    const std::string found = xdotool({"search", "--sync", "--name", "AVT Studio"});
    const std::string window = found.substr(0, found.find('\n'));
    if (!window.empty()) xdotool({"windowfocus", "--sync", window});
    return window;
  }

  // A real mouse click in the middle of the widget the status file names `widget`.
  bool click_widget(const std::string& window, const std::string& widget) {
    if (!wait_for([&](const nlohmann::json& s) { return s["widgets"].contains(widget); })) return false;
    const nlohmann::json rect = status()["widgets"][widget];
    const int x = static_cast<int>(rect[0].get<double>() + rect[2].get<double>() / 2);
    const int y = static_cast<int>(rect[1].get<double>() + rect[3].get<double>() / 2);
    xdotool({"mousemove", "--window", window, std::to_string(x), std::to_string(y)});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    xdotool({"click", "1"});
    return true;
  }

  // xdotool with arguments; its stdout.
  std::string xdotool(const std::vector<std::string>& args) {
    std::string out;
    const int code = testing::run_program(xdotool_, args, dir_ / "xdotool", env(), &out, 30);
    EXPECT_EQ(code, 0) << "xdotool " << args.front();
    return out;
  }

  // The studio's latest status (empty object before the first frame).
  nlohmann::json status() const {
    const std::string text = testing::read_text(dir_ / "status.json");
    return text.empty() ? nlohmann::json::object() : nlohmann::json::parse(text);
  }

  // Waits up to `timeout_s` for `condition` on the status.
  template <typename Condition>
  bool wait_for(Condition condition, double timeout_s = 20) {
    const auto deadline = Clock::now() + std::chrono::duration<double>(timeout_s);
    while (Clock::now() < deadline) {
      const nlohmann::json s = status();
      if (!s.empty() && condition(s)) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

  std::string xdotool_;
  fs::path dir_;
  std::optional<XServer> x_;
};

TEST_F(StudioWindow, KeysAndClicksFromXdotoolDriveTheStudio) {
  testing::ChildProcess studio(kAvt,
                               {"studio", kScene.string(), "--status-file", (dir_ / "status.json").string(), "--out",
                                (dir_ / "out").string(), "--width", std::to_string(kWidthPx), "--height",
                                std::to_string(kHeightPx)},
                               dir_ / "studio", env());
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["frame"].get<long>() > 10; }, 60))
      << studio.err();
  EXPECT_FALSE(status()["offscreen"].get<bool>());

  // The window, focused so that the keyboard goes to it (there is no window manager).
  const std::string found = xdotool({"search", "--sync", "--name", "AVT Studio"});
  const std::string window = found.substr(0, found.find('\n'));
  ASSERT_FALSE(window.empty());
  xdotool({"windowfocus", "--sync", window});

  // Space: play.
  xdotool({"key", "space"});
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["sim"]["playing"].get<bool>(); }))
      << "Space did not start the simulation";

  // Held W: continuous forward thrust (action 5) while held, and none after.
  xdotool({"keydown", "w"});
  EXPECT_TRUE(wait_for([](const nlohmann::json& s) { return s["sim"]["action"] == 5; }, 10));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  xdotool({"keyup", "w"});
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["sim"]["action"] == 0; }, 10));
  const double vz = status()["sim"]["chaser_v_I_mps"][2].get<double>();
  EXPECT_GT(vz, 0.2) << "forward speed after holding W";  // 50 N / 113.9 kg for ~1.5 s: ~0.6 m/s

  // A click on the agent panel's PBVS (KCF) button switches the agent live.
  const nlohmann::json rect = status()["widgets"]["agent/pbvs:kcf"];
  ASSERT_TRUE(rect.is_array());
  const int x = static_cast<int>(rect[0].get<double>() + rect[2].get<double>() / 2);
  const int y = static_cast<int>(rect[1].get<double>() + rect[3].get<double>() / 2);
  xdotool({"mousemove", "--window", window, std::to_string(x), std::to_string(y)});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  xdotool({"click", "1"});
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["sim"]["agent"] == "pbvs:kcf"; }))
      << "the click did not switch the agent";
  EXPECT_TRUE(wait_for([](const nlohmann::json& s) { return s["sim"]["has_estimate"].get<bool>(); }));

  // F12: a screenshot of the window, showing the PBVS box over the chaser camera.
  xdotool({"key", "F12"});
  const fs::path shot_file = dir_ / "out" / "screenshot-001.png";
  ASSERT_TRUE(wait_for([&](const nlohmann::json&) { return fs::exists(shot_file); }));
  const cv::Mat shot = cv::imread(shot_file.string());
  ASSERT_EQ(shot.size(), cv::Size(kWidthPx, kHeightPx));
  const PanelRect camera = studio_layout(ImVec2(kWidthPx, kHeightPx)).camera;
  const cv::Rect camera_px(static_cast<int>(camera.position.x), static_cast<int>(camera.position.y),
                           static_cast<int>(camera.size.x), static_cast<int>(camera.size.y));
  cv::Mat agent_yellow;
  cv::inRange(shot(camera_px), cv::Scalar(0, 180, 220), cv::Scalar(90, 235, 255), agent_yellow);
  EXPECT_GT(cv::countNonZero(agent_yellow), 100) << "no PBVS box in the screenshot";

  // Ctrl-C closes the studio cleanly.
  studio.signal(SIGINT);
  EXPECT_EQ(studio.wait(30), 130) << studio.err();
}

}  // namespace
}  // namespace avt

namespace avt {
namespace {

TEST_F(StudioWindow, ARealMouseDragMovesATargetAndCtrlZPutsItBack) {
  testing::ChildProcess studio = start_studio("studio");
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["frame"].get<long>() > 10; }, 60)) << studio.err();
  const std::string window = focus_window();
  ASSERT_FALSE(window.empty());
  // Follow off, so the view stays where it is while the target moves.
  ASSERT_TRUE(click_widget(window, "observer/follow"));
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["widgets"].contains("observer/target-0"); }));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const nlohmann::json before = status();
  const nlohmann::json spot = before["widgets"]["observer/target-0"];
  const int x = static_cast<int>(spot[0].get<double>() + spot[2].get<double>() / 2);
  const int y = static_cast<int>(spot[1].get<double>() + spot[3].get<double>() / 2);
  // Press on the target, move 50 px right in small steps, release.
  xdotool({"mousemove", "--window", window, std::to_string(x), std::to_string(y)});
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  xdotool({"mousedown", "1"});
  for (int dx = 5; dx <= 50; dx += 5) {
    xdotool({"mousemove", "--window", window, std::to_string(x + dx), std::to_string(y)});
    std::this_thread::sleep_for(std::chrono::milliseconds(60));
  }
  xdotool({"mouseup", "1"});
  // One edit: the target's start is fixed where it was dropped, and the live target is there.
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["ui"]["history"]["labels"].size() == 2; }))
      << "the drag made no edit";
  const auto p_C_T = [](const nlohmann::json& s) {
    const nlohmann::json& p = s["ui"]["draft"]["targets"][0]["initial"]["p_C_T_m"];
    return Eigen::Vector3d(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  };
  const nlohmann::json after = status();
  EXPECT_GT((p_C_T(after) - p_C_T(before)).norm(), 0.2);
  EXPECT_FALSE(after["ui"]["draft"]["targets"][0]["initial"]["random"].get<bool>());
  // Ctrl+Z: the start as it was.
  xdotool({"key", "ctrl+z"});
  ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["ui"]["history"]["current"] == 0; }))
      << "Ctrl+Z did not undo";
  EXPECT_LT((p_C_T(status()) - p_C_T(before)).norm(), 1e-9);
  studio.signal(SIGINT);
  EXPECT_EQ(studio.wait(30), 130);
}

// No lost edits: a studio killed with SIGKILL leaves its unsaved edits in the recovery file,
// and the next one offers them; Restore brings them back into the editor, Discard drops them.
TEST_F(StudioWindow, EditsOfAKilledStudioAreOfferedAtTheNextStart) {
  std::size_t targets_before = 0;
  {
    testing::ChildProcess studio = start_studio("studio1");
    ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["frame"].get<long>() > 10; }, 60)) << studio.err();
    targets_before = status()["ui"]["draft_targets"].get<std::size_t>();
    const std::string window = focus_window();
    ASSERT_FALSE(window.empty());
    // An edit: open the library and its asteroids, then the first model's "Add" button.
    ASSERT_TRUE(click_widget(window, "editor/library"));
    ASSERT_TRUE(click_widget(window, "editor/library-asteroid"));
    std::string add;
    wait_for([&](const nlohmann::json& s) {
      for (const auto& [name, rect] : s["widgets"].items())
        if (name.rfind("editor/add-", 0) == 0 && name != "editor/add-mesh") add = name;
      return !add.empty();
    });
    ASSERT_FALSE(add.empty()) << "no library Add button in the status file";
    ASSERT_TRUE(click_widget(window, add));
    ASSERT_TRUE(wait_for([&](const nlohmann::json& s) {
      return s["ui"]["draft_targets"].get<std::size_t>() == targets_before + 1 && s["ui"]["unsaved_edits"].get<bool>();
    })) << "the click did not add a target";
    // The recovery file follows within its period (3 s); then the studio dies without warning.
    ASSERT_TRUE(wait_for([&](const nlohmann::json&) { return fs::exists(recovery_file()); }, 30));
    studio.signal(SIGKILL);
    studio.wait(30);
  }
  ASSERT_TRUE(fs::exists(recovery_file()));

  // The next studio offers the edits; the editor still shows the file's scene until Restore.
  {
    testing::ChildProcess studio = start_studio("studio2");
    ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["frame"].get<long>() > 10; }, 60)) << studio.err();
    EXPECT_EQ(status()["ui"]["draft_targets"].get<std::size_t>(), targets_before);
    const std::string window = focus_window();
    ASSERT_TRUE(click_widget(window, "recovery/restore")) << "no recovery offer";
    EXPECT_TRUE(wait_for([&](const nlohmann::json& s) {
      return s["ui"]["draft_targets"].get<std::size_t>() == targets_before + 1;
    })) << "Restore did not bring the edit back";
    studio.signal(SIGINT);
    EXPECT_EQ(studio.wait(30), 130) << studio.err();
  }
  // Still unsaved, so still kept.
  ASSERT_TRUE(fs::exists(recovery_file()));

  // Discard: the file's scene stays in the editor and the recovery file goes.
  {
    testing::ChildProcess studio = start_studio("studio3");
    ASSERT_TRUE(wait_for([](const nlohmann::json& s) { return s["frame"].get<long>() > 10; }, 60)) << studio.err();
    const std::string window = focus_window();
    ASSERT_TRUE(click_widget(window, "recovery/discard"));
    EXPECT_TRUE(wait_for([&](const nlohmann::json&) { return !fs::exists(recovery_file()); }, 30));
    EXPECT_EQ(status()["ui"]["draft_targets"].get<std::size_t>(), targets_before);
    studio.signal(SIGINT);
    EXPECT_EQ(studio.wait(30), 130) << studio.err();
  }
}

}  // namespace
}  // namespace avt
