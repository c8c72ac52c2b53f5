// `avt studio --offscreen`: the whole UI drawn through OSMesa with no display, driven by a UI
// script. The screenshot shows every panel with content, matches the stored reference within
// tolerance, and the run leaves an MP4 of the window. Runs build/bin/avt as a child process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/studio/panels/layout.h"
#include "tests/app/studio/child_process.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";
const fs::path kData = fs::path(AVT_SOURCE_DIR) / "tests/testdata/studio";
// Tolerances against the reference: rasterisation may differ by a few levels between CPUs,
// and the status bar shows measured rates.
constexpr double kMaxMeanDifference = 1.5;      // grey levels
constexpr double kMaxChangedFraction = 0.004;   // of pixels differing by more than 40 levels

// A new folder for this process (ctest runs tests of one binary in parallel processes).
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / (name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

cv::Rect rect_of(const PanelRect& p) {
  return cv::Rect(static_cast<int>(p.position.x), static_cast<int>(p.position.y), static_cast<int>(p.size.x),
                  static_cast<int>(p.size.y));
}

class StudioOffscreen : public ::testing::Test {
 protected:
  // One scripted run shared by the tests: the screenshot, the video, the last status.
  static void SetUpTestSuite() {
    out_ = new fs::path(fresh_dir("avt_studio_offscreen_test"));
    // From the source folder, so the scene path the editor shows is the same on every machine.
    const std::vector<std::string> args = {"studio", "tests/testdata/studio/scene.json", "--offscreen", "--ui-script",
                                           (kData / "screenshot.json").string(), "--out", out_->string(),
                                           "--status-file", (*out_ / "status.json").string()};
    testing::ChildProcess studio(kAvt, args, *out_ / "capture", {}, AVT_SOURCE_DIR);
    code_ = studio.wait(180);
    stderr_ = new std::string(studio.err());
  }
  static void TearDownTestSuite() {
    // Outputs stay for inspection when something failed.
    if (!::testing::UnitTest::GetInstance()->Failed()) fs::remove_all(*out_);
    delete out_;
    delete stderr_;
  }

  static fs::path* out_;
  static int code_;
  static std::string* stderr_;
};
fs::path* StudioOffscreen::out_ = nullptr;
int StudioOffscreen::code_ = -1;
std::string* StudioOffscreen::stderr_ = nullptr;

TEST_F(StudioOffscreen, ScriptRunsToTheEndWithoutADisplay) {
  EXPECT_EQ(code_, 0) << *stderr_;
  const nlohmann::json status = nlohmann::json::parse(testing::read_text(*out_ / "status.json"));
  EXPECT_TRUE(status["offscreen"].get<bool>());
  EXPECT_EQ(status["sim"]["step"], 12);
  EXPECT_EQ(status["sim"]["agent"], "pbvs:kcf");
  EXPECT_EQ(status["sim"]["commands_applied"], status["ui"]["commands_sent"]);
}

TEST_F(StudioOffscreen, ScreenshotShowsEveryPanelWithContent) {
  const cv::Mat shot = cv::imread((*out_ / "studio.png").string());
  ASSERT_FALSE(shot.empty()) << *stderr_;
  ASSERT_EQ(shot.size(), cv::Size(1600, 900));
  const StudioLayout l = studio_layout(ImVec2(1600, 900));
  const std::pair<const char*, PanelRect> panels[] = {
      {"editor", l.editor},   {"observer", l.observer}, {"plots", l.plots},     {"teleop", l.teleop},
      {"camera", l.camera},   {"controls", l.controls}, {"agent", l.agent},     {"recording", l.recording},
      {"status", l.status}};
  for (const auto& [name, rect] : panels) {
    cv::Mat grey;
    cv::cvtColor(shot(rect_of(rect)), grey, cv::COLOR_BGR2GRAY);
    cv::Scalar mean, stddev;
    cv::meanStdDev(grey, mean, stddev);
    EXPECT_GT(stddev[0], 8.0) << name << " panel looks empty";
  }
  // The world views carry rendered pixels: the box in the chaser camera, chaser and box seen
  // by the observer (anything brighter than the UI's dark greys).
  for (const PanelRect& view : {l.camera, l.observer}) {
    cv::Mat grey;
    cv::cvtColor(shot(rect_of(view)), grey, cv::COLOR_BGR2GRAY);
    EXPECT_GT(cv::countNonZero(grey > 90), 2000);
  }
  // The PBVS box and the ground-truth box are drawn over the camera image.
  cv::Mat agent_yellow, truth_green;
  cv::inRange(shot(rect_of(l.camera)), cv::Scalar(0, 180, 220), cv::Scalar(90, 235, 255), agent_yellow);
  cv::inRange(shot(rect_of(l.camera)), cv::Scalar(80, 200, 50), cv::Scalar(140, 255, 110), truth_green);
  EXPECT_GT(cv::countNonZero(agent_yellow), 100);
  EXPECT_GT(cv::countNonZero(truth_green), 100);
}

TEST_F(StudioOffscreen, ScreenshotMatchesTheReferenceWithinTolerance) {
  const fs::path reference_file = kData / "reference.png";
  const cv::Mat shot = cv::imread((*out_ / "studio.png").string());
  ASSERT_FALSE(shot.empty());
  // AVT_UPDATE_REFERENCE=1 stores this run's screenshot as the new reference.
  if (std::getenv("AVT_UPDATE_REFERENCE")) {
    fs::copy_file(*out_ / "studio.png", reference_file, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "reference updated: " << reference_file;
  }
  const cv::Mat reference = cv::imread(reference_file.string());
  ASSERT_FALSE(reference.empty()) << "missing " << reference_file;
  ASSERT_EQ(reference.size(), shot.size());
  cv::Mat difference, grey;
  cv::absdiff(shot, reference, difference);
  cv::cvtColor(difference, grey, cv::COLOR_BGR2GRAY);
  const double mean = cv::mean(grey)[0];
  const double changed = cv::countNonZero(grey > 40) / static_cast<double>(grey.total());
  EXPECT_LT(mean, kMaxMeanDifference);
  EXPECT_LT(changed, kMaxChangedFraction);
  if (HasFailure()) cv::imwrite((*out_ / "difference.png").string(), difference * 4);
}

TEST_F(StudioOffscreen, RunLeavesAPlayableVideoOfTheWindow) {
  const fs::path video = *out_ / "studio.mp4";
  ASSERT_TRUE(fs::exists(video));
  std::string probe;
  const int code = testing::run_program(testing::find_program("ffprobe"),
                                        {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                         "stream=nb_read_frames,codec_name,width,height", "-of", "csv=p=0",
                                         video.string()},
                                        *out_ / "ffprobe", {}, &probe);
  ASSERT_EQ(code, 0);
  EXPECT_NE(probe.find("h264,1600,900,"), std::string::npos) << probe;
  const int frames = std::stoi(probe.substr(probe.rfind(',') + 1));
  EXPECT_GE(frames, 20);
}

// ffprobe's "codec,frames" for the first video stream of `video`.
std::string probe_video(const fs::path& video, const fs::path& capture) {
  std::string out;
  testing::run_program(testing::find_program("ffprobe"),
                       {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=codec_name,nb_read_frames", "-of", "csv=p=0", video.string()},
                       capture, {}, &out);
  return out.substr(0, out.find('\n'));
}

TEST(StudioRecording, PanelButtonsWriteVideosAndTheTrajectoryAndTheMouseSteersTheView) {
  const fs::path out = fresh_dir("avt_studio_recording_test");
  testing::ChildProcess studio(kAvt,
                               {"studio", "tests/testdata/studio/scene.json", "--offscreen", "--ui-script",
                                (kData / "recording.json").string(), "--out", out.string(), "--status-file",
                                (out / "status.json").string()},
                               out / "capture", {}, AVT_SOURCE_DIR);
  ASSERT_EQ(studio.wait(180), 0) << studio.err();
  // The window video holds the frames drawn while recording; the camera video one frame per
  // step taken while recording (8).
  EXPECT_EQ(probe_video(out / "camera-001.mp4", out / "probe"), "h264,8");
  const std::string window = probe_video(out / "window-001.mp4", out / "probe");
  ASSERT_EQ(window.rfind("h264,", 0), 0u) << window;
  EXPECT_GE(std::stoi(window.substr(5)), 10);
  // Trajectory: header, the reset row and 8 steps.
  std::ifstream csv(out / "trajectory-001.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 10);
  // Drag orbits (0.3 deg/px), the wheel zooms (0.9 per step), F1 opens the help.
  const nlohmann::json status = nlohmann::json::parse(testing::read_text(out / "status.json"));
  const nlohmann::json& orbit = status["ui"]["orbit"];
  EXPECT_NEAR(orbit["yaw_deg"].get<double>(), -38 + 50 * 0.3, 1e-6);
  EXPECT_NEAR(orbit["distance_m"].get<double>(), 12 * 0.9 * 0.9, 1e-6);
  EXPECT_TRUE(status["ui"]["help"].get<bool>());
  EXPECT_TRUE(fs::exists(out / "help.png"));
  if (!HasFailure()) fs::remove_all(out);
}

TEST(StudioCommand, OffscreenWithoutAScriptIsABadCommandLine) {
  const fs::path dir = fresh_dir("avt_studio_bad_flags");
  testing::ChildProcess studio(kAvt, {"studio", (kData / "scene.json").string(), "--offscreen"}, dir);
  EXPECT_EQ(studio.wait(60), 2);
  EXPECT_NE(studio.err().find("--offscreen: needs --ui-script FILE"), std::string::npos) << studio.err();
  fs::remove_all(dir);
}

TEST(StudioCommand, BadScriptIsReportedWithItsFieldBeforeAnythingOpens) {
  const fs::path dir = fresh_dir("avt_studio_bad_script");
  std::ofstream(dir / "bad.json") << R"({"actions": [{"click": 3}]})";
  testing::ChildProcess studio(kAvt, {"studio", (kData / "scene.json").string(), "--offscreen", "--ui-script",
                                      (dir / "bad.json").string(), "--out", (dir / "out").string()},
                               dir);
  EXPECT_EQ(studio.wait(60), 2);
  EXPECT_NE(studio.err().find("$.actions[0].click"), std::string::npos) << studio.err();
  fs::remove_all(dir);
}

TEST(StudioCommand, SceneWithAMissingMeshFailsLikeAvtRun) {
  const fs::path dir = fresh_dir("avt_studio_bad_scene");
  std::ofstream(dir / "scene.json") << R"({"targets": [{"mesh_path": "nowhere.obj"}]})";
  testing::ChildProcess studio(kAvt, {"studio", (dir / "scene.json").string(), "--offscreen", "--ui-script",
                                      (kData / "screenshot.json").string(), "--out", (dir / "out").string()},
                               dir);
  EXPECT_EQ(studio.wait(60), 2);
  EXPECT_NE(studio.err().find("$.targets[0].mesh_path"), std::string::npos) << studio.err();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace avt
