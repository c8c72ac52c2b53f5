// `avt study motion` and `avt study qmap` end to end, as a user runs them.
#include <gtest/gtest.h>

#include "tests/app/avt_command.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "agents/dqn/q_model.h"

namespace avt {
namespace {

namespace fs = std::filesystem;

int run(const std::string& arguments, const fs::path& log) { return avt::testing::run_avt(arguments, log); }
std::string read(const fs::path& path) { return avt::testing::read_text(path); }
fs::path fresh_dir(const std::string& name) { return avt::testing::fresh_dir("study_" + name); }

int lines(const fs::path& csv) {
  std::ifstream in(csv);
  int n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(MotionStudy, OracleMovesAlongEveryPattern) {
  const fs::path dir = fresh_dir("motion");
  ASSERT_EQ(run("study motion --agent oracle --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read(dir / "log.txt");
  for (const char* file : {"motion_actions.csv", "motion_agreement.csv", "summary.json", "actions_by_pattern.png",
                           "agreement.png"})
    EXPECT_TRUE(fs::exists(dir / "out" / file)) << file;
  // Two quick targets x six patterns x eleven actions.
  EXPECT_EQ(lines(dir / "out" / "motion_actions.csv"), 1 + 2 * 6 * 11);
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  // The oracle waits while the error is under half a step, then follows: never against the motion.
  for (const auto& [pattern, agreement] : summary["agreement_per_pattern"].items())
    EXPECT_GT(agreement.get<double>(), 0.4) << pattern;
}

// The gain study flies its grid and keeps one row per gain set; the oracle, on the true state,
// never loses its "tracker".
TEST(GainStudy, QuickOracleWritesOneRowPerGainSet) {
  const fs::path dir = fresh_dir("gains");
  ASSERT_EQ(run("study gains --agent oracle --actuator velocity --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read(dir / "log.txt");
  std::ifstream in(dir / "out" / "gains.csv");
  std::string header, row;
  std::getline(in, header);
  EXPECT_EQ(header, "kp,ki,kd,episodes,ael,aer,lost,mean_error_tracked_m");
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    std::vector<std::string> cells;
    std::stringstream cells_in(row);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 8u) << row;
    EXPECT_EQ(cells[3], "1") << row;      // one start
    EXPECT_EQ(cells[4], "60.00") << row;  // held for all 60 steps
    EXPECT_EQ(cells[6], "0") << row;      // the true state is never lost
  }
  EXPECT_EQ(rows, 2);
  EXPECT_EQ(run("study gains --agent pbvs:csrt --out " + (dir / "bad").string(), dir / "bad.txt"), 2);
}

TEST(StudyCommand, MotionScoresComeWithTheirChanceLevels) {
  const fs::path dir = fresh_dir("motion_chance");
  ASSERT_EQ(run("study motion --agent random --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read(dir / "log.txt");
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  // A uniform choice agrees with 3 of 11 actions on a lateral pattern and 1 of 11 along the
  // optical axis, plus holding (1/11) while the target is within a step of r*.
  for (const char* lateral : {"left", "right", "up", "down"}) {
    EXPECT_GE(summary["chance_per_pattern"][lateral].get<double>(), 3.0 / 11 - 1e-9) << lateral;
    EXPECT_LE(summary["chance_per_pattern"][lateral].get<double>(), 4.0 / 11 + 1e-9) << lateral;
  }
  for (const char* axial : {"forward", "backward"}) {
    EXPECT_GE(summary["chance_per_pattern"][axial].get<double>(), 1.0 / 11 - 1e-9) << axial;
    EXPECT_LE(summary["chance_per_pattern"][axial].get<double>(), 2.0 / 11 + 1e-9) << axial;
  }
}

TEST(StudyCommand, DiscreteOracleAgreesWithEveryPatternAtLeastAsOftenAsChance) {
  const fs::path dir = fresh_dir("motion_discrete");
  ASSERT_EQ(run("study motion --agent oracle:discrete --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read(dir / "log.txt");
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  // It holds while the target is within a step and then follows it: every decision agrees.
  for (const auto& [pattern, agreement] : summary["agreement_per_pattern"].items())
    EXPECT_GT(agreement.get<double>(), 0.9) << pattern;
}

TEST(MotionStudy, WorksForATrackerAgentToo) {
  const fs::path dir = fresh_dir("motion_pbvs");
  ASSERT_EQ(run("study motion --agent pbvs:kcf --quick --targets satellite_03 --out " + (dir / "out").string(),
                dir / "log.txt"),
            0)
      << read(dir / "log.txt");
  EXPECT_EQ(lines(dir / "out" / "motion_agreement.csv"), 1 + 6);
}

TEST(QmapStudy, WritesEpisodeAndSpatialHeatmapsOnTheRequestedGrid) {
  const fs::path dir = fresh_dir("qmap");
  NetworkSpec spec;
  spec.resolution_px = 32;
  QModel(spec, 3).save(dir / "untrained.avtdqn", {});
  ASSERT_EQ(run("study qmap --agent dqn:" + (dir / "untrained.avtdqn").string() +
                    " --quick --targets capsule_03 --out " + (dir / "out").string(),
                dir / "log.txt"),
            0)
      << read(dir / "log.txt");
  const fs::path out = dir / "out";
  for (const char* file : {"qmap_episode_capsule_03.csv", "qmap_episode_capsule_03.png", "qmap_spatial_capsule_03.csv",
                           "qmap_spatial_capsule_03_z3.png", "qmap_spatial_capsule_03_z5.png", "qmap_spatial_capsule_03_z7.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  // Quick grid: x, y in {-2, -1, 0, 1, 2} at z 3, 5, 7; the target really sits at each point.
  std::ifstream csv(out / "qmap_spatial_capsule_03.csv");
  std::string line;
  std::getline(csv, line);
  int points = 0;
  while (std::getline(csv, line)) {
    double x, y, z;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &x, &y, &z), 3) << line;
    EXPECT_NEAR(x, std::round(x), 0.01) << line;
    EXPECT_NEAR(y, std::round(y), 0.01) << line;
    EXPECT_NEAR(z, std::round(z), 0.01) << line;
    EXPECT_LE(std::fabs(x), 2.01);
    ++points;
  }
  EXPECT_EQ(points, 3 * 5 * 5);
}

TEST(QmapStudy, AnAgentWithoutQValuesExitsTwoNamingTheFlag) {
  const fs::path dir = fresh_dir("qmap_random");
  EXPECT_EQ(run("study qmap --agent random --quick --out " + (dir / "out").string(), dir / "log.txt"), 2);
  EXPECT_NE(read(dir / "log.txt").find("--agent"), std::string::npos) << read(dir / "log.txt");
}

// The chaser is held still, but the agent inside still meets the scene: a position model in a
// force study is refused before any output, and --allow-mismatch runs it with a warning.
TEST(MotionStudy, AModelForAnotherActuatorExitsTwoUnlessAllowed) {
  const fs::path dir = fresh_dir("motion_mismatch");
  const std::string study =
      "study motion --agent dqn:assets/models/convnet_rgbd.avtdqn --actuator force --quick --targets asteroid_05 --out ";
  EXPECT_EQ(run(study + (dir / "refused").string(), dir / "refused.txt"), 2);
  const std::string message = read(dir / "refused.txt");
  EXPECT_NE(message.find("chaser.actuator"), std::string::npos) << message;
  EXPECT_NE(message.find("convnet_rgbd.avtdqn needs \"position\""), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(dir / "refused" / "summary.json"));
  EXPECT_EQ(run(study + (dir / "allowed").string() + " --allow-mismatch", dir / "allowed.txt"), 0)
      << read(dir / "allowed.txt");
  EXPECT_NE(read(dir / "allowed.txt").find("warning: --allow-mismatch"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "allowed" / "summary.json"));
}

}  // namespace
}  // namespace avt
