// The Study panel end to end, as a user drives it: a UI script opens the panel with the
// shipped DQN, sweeps a spatial Q map, runs one motion pattern, steps, dumps, and clicks a map
// cell. The dump must equal, byte for byte, what `avt study qmap`, `avt study motion` and
// `avt run` write for the same scene, agent and seed; the click must move the target to the
// cell. Runs build/bin/avt as child processes.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/app/avt_command.h"
#include "tests/app/studio/child_process.h"

namespace fs = std::filesystem;

namespace avt {
namespace {

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";
const std::string kScene = "tests/testdata/studio/study_scene.json";  // the target still at r*, seed 1
const std::string kAgent = "dqn:assets/models/convnet_rgbd.avtdqn";

// The scripted studio run and the three CLI runs it is compared with, in `dir`.
struct StudyRuns {
  int studio = -1, qmap = -1, motion = -1, run = -1;  // exit codes
  std::string studio_log;
};

StudyRuns run_studio_and_cli(const fs::path& dir) {
  StudyRuns r;
  const std::vector<std::string> args = {"studio", kScene, "--agent", kAgent, "--offscreen", "--ui-script",
                                         "tests/testdata/studio/study_dump.json", "--out", (dir / "studio").string(),
                                         "--status-file", (dir / "status.json").string()};
  testing::ChildProcess studio(kAvt, args, dir / "capture", {}, AVT_SOURCE_DIR);
  r.studio = studio.wait(600);
  r.studio_log = studio.err();
  // The same inputs from the command line: a sweep at z = 5 (where the target is at the
  // sweep), the 30 decisions the script steps, the left pattern, a 30-step run.
  const std::string cli = "--agent " + kAgent + " --targets single:satellite_03 --scene " + kScene;
  r.qmap = avt::testing::run_avt("study qmap " + cli + " --steps 30 --depths 5 --seed 1 --out " + (dir / "qmap").string(),
                                 dir / "qmap.txt");
  r.motion = avt::testing::run_avt("study motion " + cli + " --patterns left --steps 50 --out " + (dir / "motion").string(),
                                   dir / "motion.txt");
  r.run = avt::testing::run_avt("run " + kScene + " --agent " + kAgent + " --seed 1 --steps 30 --no-video --out " +
                                    (dir / "run").string(),
                                dir / "run.txt");
  return r;
}

void expect_same_file(const fs::path& a, const fs::path& b) {
  ASSERT_TRUE(fs::exists(a)) << a;
  ASSERT_TRUE(fs::exists(b)) << b;
  EXPECT_EQ(avt::testing::read_text(a), avt::testing::read_text(b)) << a << " differs from " << b;
}

// The spatial map and Q over time: as `avt study qmap` writes them.
void expect_qmap_dump_equals_cli(const fs::path& dir) {
  for (const char* file : {"qmap_spatial_satellite_03.csv", "qmap_spatial_satellite_03_z5.png",
                           "qmap_episode_satellite_03.csv", "qmap_episode_satellite_03.png"})
    expect_same_file(dir / "studio" / file, dir / "qmap" / file);
}

// The motion study: as `avt study motion` writes it.
void expect_motion_dump_equals_cli(const fs::path& dir) {
  for (const char* file : {"motion_actions.csv", "motion_agreement.csv", "summary.json", "actions_by_pattern.png",
                           "agreement.png"})
    expect_same_file(dir / "studio" / file, dir / "motion" / file);
  // One pattern of one target: eleven action rows, and the DQN follows the target left.
  const nlohmann::json summary = nlohmann::json::parse(avt::testing::read_text(dir / "studio" / "summary.json"));
  EXPECT_EQ(summary["agreement_per_pattern"].size(), 1u);
  EXPECT_GT(summary["agreement"].get<double>(), summary["chance"].get<double>());
}

// The action statistics: as `avt run` writes them.
void expect_actions_dump_equals_cli(const fs::path& dir) {
  for (const char* file : {"actions.csv", "actions.png"}) expect_same_file(dir / "studio" / file, dir / "run" / file);
  EXPECT_TRUE(fs::exists(dir / "studio" / "actions_episode.csv"));
}

// Every view of the panel was drawn, and the maps are not blank.
void expect_every_view_drawn(const fs::path& dir, const nlohmann::json& status) {
  const nlohmann::json widgets = status["widgets"];
  for (const char* name : {"study/q-over-time", "study/qmap-image-0", "study/qmap-image-11", "study/actions-episode",
                           "study/actions-session", "study/motion-result", "study/dump"})
    EXPECT_TRUE(widgets.contains(name)) << name;
  // The twelve maps are not blank: the greedy map shows several actions, each Q map a gradient.
  const cv::Mat shot = cv::imread((dir / "studio" / "study.png").string());
  ASSERT_FALSE(shot.empty());
  const nlohmann::json map = widgets["study/qmap-image-0"];
  const cv::Rect r(static_cast<int>(map[0].get<double>()), static_cast<int>(map[1].get<double>()),
                   static_cast<int>(map[2].get<double>()), static_cast<int>(map[3].get<double>()));
  cv::Scalar mean, stddev;
  cv::meanStdDev(shot(r), mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 10) << "a flat Q map";
}

// The script's last click, on the top-left cell of the 9 x 9 grid at z = 5: x = y = -2 m.
void expect_target_at_clicked_cell(const nlohmann::json& status) {
  const nlohmann::json p = status["sim"]["p_C_T_m"];
  EXPECT_NEAR(p[0].get<double>(), -2.0, 1e-3);
  EXPECT_NEAR(p[1].get<double>(), -2.0, 1e-3);
  EXPECT_NEAR(p[2].get<double>(), 5.0, 1e-3);
}

// One test (the studio run is shared and costs about 20 s): each check a function above.
TEST(StudioStudy, ScriptedPanelDumpsWhatTheCliWritesAndAClickOnAMapCellMovesTheTarget) {
  const fs::path dir = avt::testing::fresh_dir("studio_study");
  const StudyRuns runs = run_studio_and_cli(dir);
  ASSERT_EQ(runs.studio, 0) << runs.studio_log;
  ASSERT_EQ(runs.qmap, 0) << avt::testing::read_text(dir / "qmap.txt");
  ASSERT_EQ(runs.motion, 0) << avt::testing::read_text(dir / "motion.txt");
  ASSERT_EQ(runs.run, 0) << avt::testing::read_text(dir / "run.txt");
  const nlohmann::json status = nlohmann::json::parse(avt::testing::read_text(dir / "status.json"));
  expect_qmap_dump_equals_cli(dir);
  expect_motion_dump_equals_cli(dir);
  expect_actions_dump_equals_cli(dir);
  expect_every_view_drawn(dir, status);
  expect_target_at_clicked_cell(status);
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace avt
