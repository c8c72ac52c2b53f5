// An experiment whose runs fly their own scenes (the illumination experiment's conditions):
// each run gets its own folder and evaluates its own scene, and the report names the condition.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/app/avt_command.h"
#include "tests/app/eval/merged_output.h"

namespace {

namespace fs = std::filesystem;
using avt::testing::read_json;
using avt::testing::read_text;

TEST(ExperimentConditions, EachRunEvaluatesItsOwnScene) {
  const fs::path dir = avt::testing::fresh_dir("experiment_conditions");
  const fs::path log = dir / "log.txt";
  ASSERT_EQ(avt::testing::run_avt("experiment tiny_conditions --folder tests/testdata/experiments --quick --out " +
                                      dir.string(),
                                  log),
            0)
      << read_text(log);
  const fs::path base = dir / "00_random_force_none_base", reward2 = dir / "01_random_force_none_reward2";
  ASSERT_TRUE(fs::exists(base / "summary.json"));
  ASSERT_TRUE(fs::exists(reward2 / "summary.json"));
  // The second scene pays 2 instead of 1 per step in view; the random agent flies the same
  // episodes (same seeds), so its return is higher by one per step in view, and its length equal.
  const nlohmann::json base_overall = read_json(base / "summary.json")["overall"];
  const nlohmann::json reward2_overall = read_json(reward2 / "summary.json")["overall"];
  EXPECT_EQ(reward2_overall["ael"], base_overall["ael"]);
  EXPECT_GT(reward2_overall["aer"].get<double>(), base_overall["aer"].get<double>());
  const std::string report = read_text(dir / "report.md");
  EXPECT_NE(report.find("| condition |"), std::string::npos) << report;
  EXPECT_NE(report.find("| reward2, none |"), std::string::npos) << report;
  // --quick flies the file's quick_targets only, in their order.
  EXPECT_EQ(base_overall["episodes"], 2);
  const std::string results = read_text(base / "results.csv");
  EXPECT_LT(results.find("satellite_03"), results.find("capsule_03")) << results;
  EXPECT_EQ(results.find("asteroid"), std::string::npos) << results;
  // The paper's Table 2 figure for random force stands beside the paper's scene only.
  const std::size_t base_line = report.find("| base, none |"), reward2_line = report.find("| reward2, none |");
  ASSERT_NE(base_line, std::string::npos) << report;
  const std::string base_row = report.substr(base_line, report.find('\n', base_line) - base_line);
  const std::string reward2_row = report.substr(reward2_line, report.find('\n', reward2_line) - reward2_line);
  EXPECT_NE(base_row.find("| 60.72 | -863.89 |"), std::string::npos) << base_row;
  EXPECT_NE(reward2_row.find("| - | - |"), std::string::npos) << reward2_row;
  // One frame strip per condition, each pointing at a file that exists.
  for (const fs::path& row : {base, reward2}) {
    const std::string link = "(" + row.filename().string() + "/frames.png)";
    EXPECT_NE(report.find(link), std::string::npos) << link;
    EXPECT_TRUE(fs::exists(row / "frames.png"));
  }
}

}  // namespace

namespace {

// A sharded run stopped half-way: --merge refuses, --merge --partial merges the rows every
// shard finished and names the others in the report and summary.json.
TEST(ExperimentConditions, PartialMergeTakesTheFinishedRowsOnly) {
  const fs::path dir = avt::testing::fresh_dir("experiment_partial_merge");
  const std::string common = "experiment tiny_conditions --folder tests/testdata/experiments --quick --out " + dir.string();
  for (const char* shard : {"1/2", "2/2"})
    ASSERT_EQ(avt::testing::run_avt(common + " --shard " + shard, dir / "shard.txt"), 0) << read_text(dir / "shard.txt");
  // Shard 2 "did not finish" the second row.
  fs::remove(dir / "shards/2-of-2/01_random_force_none_reward2/shard.json");
  EXPECT_EQ(avt::testing::run_avt(common + " --merge", dir / "merge.txt"), 2) << read_text(dir / "merge.txt");
  EXPECT_NE(read_text(dir / "merge.txt").find("01_random_force_none_reward2/shard.json"), std::string::npos)
      << read_text(dir / "merge.txt");
  ASSERT_EQ(avt::testing::run_avt(common + " --merge --partial", dir / "partial.txt"), 0) << read_text(dir / "partial.txt");
  const nlohmann::json summary = read_json(dir / "summary.json");
  ASSERT_EQ(summary["rows"].size(), 1u);
  EXPECT_EQ(summary["rows"][0]["overall"]["episodes"], 2);
  ASSERT_EQ(summary["unfinished_rows"].size(), 1u);
  EXPECT_NE(summary["unfinished_rows"][0].get<std::string>().find("reward2"), std::string::npos);
  const std::string report = read_text(dir / "report.md");
  EXPECT_NE(report.find("**Partial:** 1 of 2 rows"), std::string::npos) << report;
  EXPECT_EQ(report.find("| reward2, none |"), std::string::npos) << report;
  EXPECT_EQ(avt::testing::run_avt(common + " --partial", dir / "alone.txt"), 2) << "--partial needs --merge";
}

}  // namespace
