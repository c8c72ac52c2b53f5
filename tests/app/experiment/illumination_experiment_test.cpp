// `avt experiment illumination --quick`: every tracker under each of the eight skies, each
// condition flying its own scene, with one frame strip per condition in the report.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "tests/app/avt_command.h"
#include "tests/app/eval/merged_output.h"

namespace {

namespace fs = std::filesystem;
using avt::testing::read_json;
using avt::testing::read_text;

// The report's table line that starts with `start` (empty when there is none).
std::string table_line(const std::string& report, const std::string& start) {
  const std::size_t begin = report.find("\n" + start);
  if (begin == std::string::npos) return {};
  return report.substr(begin + 1, report.find('\n', begin + 1) - begin - 1);
}

TEST(IlluminationExperiment, QuickFliesEveryTrackerUnderEachSkyWithItsFrameStrip) {
  const fs::path dir = avt::testing::fresh_dir("illumination_experiment");
  ASSERT_EQ(avt::testing::run_avt("experiment illumination --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read_text(dir / "log.txt");
  const nlohmann::json summary = read_json(dir / "out/summary.json");
  ASSERT_EQ(summary["rows"].size(), 64u);  // eight trackers x eight conditions
  std::set<std::string> scenes;
  for (std::size_t i = 0; i < summary["rows"].size(); ++i) {
    const nlohmann::json& row = summary["rows"][i];
    // --quick flies the file's quick_targets: the held-out satellite, once.
    EXPECT_EQ(row["overall"]["episodes"].get<int>(), 1) << i;
    EXPECT_EQ(row["per_target"].size(), 1u) << i;
    scenes.insert(row["scene"].get<std::string>());
  }
  // The paper's base scene and the five skies (the noise rows fly the front-lit one).
  EXPECT_EQ(scenes.size(), 6u);
  EXPECT_TRUE(scenes.count("scenes/experiments/illumination/earth_behind.json"));
  const std::string report = read_text(dir / "out/report.md");
  for (const char* condition : {"today", "front-lit", "side-lit", "back-lit", "earth-behind", "eclipse-30s",
                                "camera-noise", "depth-model"})
    EXPECT_NE(report.find(std::string("![") + condition + "]("), std::string::npos) << condition;
  // Each strip is drawn from its own sky: the back-lit frames are not the front-lit ones.
  const std::string front = read_text(dir / "out/05_pbvs_kcf_force_none_front_lit/frames.png");
  const std::string back = read_text(dir / "out/15_pbvs_kcf_force_none_back_lit/frames.png");
  ASSERT_FALSE(front.empty());
  ASSERT_FALSE(back.empty());
  EXPECT_NE(front, back);
  // No paper figure beside a row that flies its own sky; the paper's sky keeps it.
  EXPECT_NE(table_line(report, "| PBVS (KCF) | force | side-lit, none |").find("| - | - |"), std::string::npos) << report;
  EXPECT_NE(table_line(report, "| PBVS (KCF) | force | today, none |").find("| 366.58 | 904.32 |"), std::string::npos)
      << report;
}

}  // namespace
