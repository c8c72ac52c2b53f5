// `avt experiment orbit --quick`: every agent under free, HCW and two-body + J2 dynamics from
// the same starts, with delta-v and propellant in every row (docs/orbit.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <vector>
#include <string>

#include "tests/app/avt_command.h"
#include "tests/app/eval/merged_output.h"

namespace {

namespace fs = std::filesystem;
using avt::testing::read_json;
using avt::testing::read_text;

// The target and seed cells of each results.csv line.
std::vector<std::string> seeds(const fs::path& results) {
  std::vector<std::string> cells;
  std::istringstream lines(read_text(results));
  for (std::string line; std::getline(lines, line);) {
    const std::size_t second_comma = line.find(',', line.find(',') + 1);
    cells.push_back(line.substr(0, line.find(',', second_comma + 1)));
  }
  return cells;
}

TEST(OrbitExperiment, QuickRunsEveryAgentUnderEachModelWithItsSpend) {
  const fs::path dir = avt::testing::fresh_dir("orbit_experiment");
  ASSERT_EQ(avt::testing::run_avt("experiment orbit --quick --out " + (dir / "out").string(), dir / "log.txt"), 0)
      << read_text(dir / "log.txt");
  const nlohmann::json summary = read_json(dir / "out/summary.json");
  ASSERT_EQ(summary["rows"].size(), 15u);  // five agents x three models
  for (std::size_t i = 0; i < summary["rows"].size(); ++i) {
    const nlohmann::json& overall = summary["rows"][i]["overall"];
    EXPECT_GT(overall["episodes"].get<int>(), 0) << i;
    ASSERT_TRUE(overall.contains("delta_v_mps")) << i;
    EXPECT_GE(overall["delta_v_mps"].get<double>(), 0.0) << i;
    EXPECT_GE(overall["propellant_kg"].get<double>(), 0.0) << i;
  }
  // The same starts under each model: one agent's three rows have the same targets and seeds.
  EXPECT_EQ(seeds(dir / "out/00_random_force_none/results.csv"), seeds(dir / "out/01_random_force_none/results.csv"));
  EXPECT_EQ(seeds(dir / "out/00_random_force_none/results.csv"), seeds(dir / "out/02_random_force_none/results.csv"));
  const std::string report = read_text(dir / "out/report.md");
  EXPECT_NE(report.find("| delta-v (m/s) | propellant (kg) |"), std::string::npos) << report;
  EXPECT_NE(report.find("Random, two-body + J2"), std::string::npos) << report;
}

}  // namespace
