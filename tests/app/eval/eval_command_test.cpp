// `avt eval --quick` end to end, as a user runs it, and its bad-input exits.
#include <gtest/gtest.h>

#include "tests/app/avt_command.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/eval/evaluation.h"

namespace {

using avt::EpisodeRow;
using avt::read_results_csv;

namespace fs = std::filesystem;

int run(const std::string& arguments, const fs::path& log) { return avt::testing::run_avt(arguments, log); }
std::string read(const fs::path& path) { return avt::testing::read_text(path); }
fs::path fresh_dir(const std::string& name) { return avt::testing::fresh_dir("eval_" + name); }

TEST(EvalCommand, QuickRunProducesEveryFile) {
  const fs::path dir = fresh_dir("quick");
  const int code = run("eval --agent random --actuator force --quick --max-steps 40 --targets asteroid_05,capsule_03 "
                       "--video-every 3 --out " + (dir / "out").string(), dir / "log.txt");
  ASSERT_EQ(code, 0) << read(dir / "log.txt");
  const fs::path out = dir / "out";
  for (const char* file : {"results.csv", "summary.json", "report.md", "tracking_error.png", "trajectories.png",
                           "ael_by_target.png", "frames.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_TRUE(fs::exists(out / "videos" / "asteroid_05_r0.mp4"));
  // Two targets x two quick repeats: four rows after the header.
  std::ifstream csv(out / "results.csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 5);
  const nlohmann::json summary = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(summary["overall"]["episodes"], 4);
  EXPECT_LE(summary["overall"]["ael"].get<double>(), 40.0);
  EXPECT_EQ(summary["paper"]["ael"], 60.72);
  const std::string report = read(out / "report.md");
  EXPECT_NE(report.find("paper Table 2"), std::string::npos);
  EXPECT_NE(report.find("r = (1 in view, -5 out of view)"), std::string::npos);
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".part"), std::string::npos) << entry.path();
}

// A continuous action space: a scripted agent steps 0.1 m per step towards a still target 5 m
// ahead (u_z = 0.2 of the 0.5 m position step). The error after step k is 0.1 k m, always in
// view, so the return of 20 steps is sum(1 - 0.1 k) = 20 - 21 = -1 (paper Eq. 13-15).
TEST(EvalCommand, ReportHasEachTargetsActionHistogramAndEveryDecisionIsCounted) {
  const fs::path dir = avt::testing::fresh_dir("eval_actions");
  ASSERT_EQ(avt::testing::run_avt("eval --agent random --actuator force --targets asteroid_05,capsule_03 --repeats 2 "
                                  "--max-steps 30 --out " + (dir / "out").string(),
                                  dir / "log.txt"),
            0)
      << avt::testing::read_text(dir / "log.txt");
  const std::string report = avt::testing::read_text(dir / "out" / "report.md");
  EXPECT_NE(report.find("## Actions per target"), std::string::npos);
  for (const char* target : {"asteroid_05", "capsule_03"}) {
    EXPECT_TRUE(fs::exists(dir / "out" / ("actions_" + std::string(target) + ".png"))) << target;
    EXPECT_NE(report.find("(actions_" + std::string(target) + ".png)"), std::string::npos) << target;
  }
  // Each episode's counts, over the three phases, add up to its steps: one decision each.
  for (const EpisodeRow& row : read_results_csv(dir / "out" / "results.csv")) {
    int decisions = 0;
    for (const auto& phase : row.action_counts)
      for (int n : phase) decisions += n;
    EXPECT_EQ(decisions, row.length) << row.target << " #" << row.repeat;
  }
  fs::remove_all(dir);
}

TEST(EvalCommand, AScriptedContinuousAgentEarnsTheAnalyticReturn) {
  const fs::path dir = fresh_dir("continuous");
  std::ofstream(dir / "scene.json") << R"({"chaser": {"actuator": "position", "action_space": "continuous"},
    "targets": [{"model": "asteroid_05", "initial": {"random": false, "p_C_T_m": [0, 0, 5]}}]})";
  std::ofstream(dir / "script.json") << R"({"actions": [{"from_step": 0, "u": [0, 0, 0.2]}]})";
  const int code = run("eval --agent script:" + (dir / "script.json").string() + " --actuator position --scene " +
                       (dir / "scene.json").string() + " --targets asteroid_05 --repeats 1 --max-steps 20 --out " +
                       (dir / "out").string(), dir / "log.txt");
  ASSERT_EQ(code, 0) << read(dir / "log.txt");
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["overall"]["ael"].get<double>(), 20);
  EXPECT_NEAR(summary["overall"]["aer"].get<double>(), -1.0, 1e-3);
  // A continuous entry out of [-1, 1] is bad input naming the file and field.
  std::ofstream(dir / "bad.json") << R"({"actions": [{"from_step": 0, "u": [0, 0, 2]}]})";
  EXPECT_EQ(run("eval --agent script:" + (dir / "bad.json").string() + " --quick --out " + (dir / "bad").string(),
                dir / "bad.txt"),
            2);
  EXPECT_NE(read(dir / "bad.txt").find("$.actions[0].u"), std::string::npos) << read(dir / "bad.txt");
}

TEST(EvalCommand, SameOptionsGiveTheSameResults) {
  const fs::path dir = fresh_dir("repeat");
  const std::string options = "eval --agent random --repeats 2 --max-steps 30 --targets rocket_03 --seed 4 --out ";
  ASSERT_EQ(run(options + (dir / "a").string(), dir / "a.txt"), 0);
  ASSERT_EQ(run(options + (dir / "b").string(), dir / "b.txt"), 0);
  // Everything but the two timing columns (decisions/s, env steps/s) must match.
  const auto untimed = [](const fs::path& csv) {
    std::string text, line;
    std::ifstream in(csv);
    while (std::getline(in, line)) {
      std::stringstream cells(line);
      std::string cell;
      for (int column = 0; std::getline(cells, cell, ','); ++column)
        if (column != 5 && column != 6) text += cell + ",";
      text += "\n";
    }
    return text;
  };
  EXPECT_EQ(untimed(dir / "a" / "results.csv"), untimed(dir / "b" / "results.csv"));
}

TEST(EvalCommand, BadAgentActuatorPerturbationOrTargetExitsTwo) {
  const fs::path dir = fresh_dir("bad");
  const std::string out = " --out " + (dir / "out").string();
  EXPECT_EQ(run("eval --agent pbvs:siamrpn" + out, dir / "1.txt"), 2);
  EXPECT_NE(read(dir / "1.txt").find("pbvs:kcf"), std::string::npos) << "lists the valid specs";
  EXPECT_EQ(run("eval --actuator thrust" + out, dir / "2.txt"), 2);
  EXPECT_EQ(run("eval --perturb blur9" + out, dir / "3.txt"), 2);
  EXPECT_NE(read(dir / "3.txt").find("--perturb"), std::string::npos);
  EXPECT_EQ(run("eval --targets asteroid_99" + out, dir / "4.txt"), 2);
  EXPECT_EQ(run("eval --repeats 0" + out, dir / "5.txt"), 2);
  EXPECT_EQ(run("experiment table9" + out, dir / "6.txt"), 2);
  EXPECT_NE(read(dir / "6.txt").find("table2"), std::string::npos) << "lists the known experiments";
}

}  // namespace
