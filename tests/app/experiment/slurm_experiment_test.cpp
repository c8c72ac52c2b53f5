// `avt experiment table2 --quick --slurm --shards 3` against a real Slurm started on this
// machine (tests/app/eval/local_slurm.sh): the merged result must equal the unsharded run.
// If the daemons cannot start, the test fails with their logs; it never passes silently.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "tests/app/avt_command.h"
#include "tests/app/eval/merged_output.h"

namespace {

namespace fs = std::filesystem;
// The same helpers as tests/app/eval/shard_merge_test.cpp: both compare a merge with an
// unsharded run through tests/app/eval/merged_output.h.
using avt::testing::read_json;
using avt::testing::read_text;
using avt::testing::untimed;
using avt::testing::untimed_rows;

int shell(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class LocalSlurm : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = avt::testing::fresh_dir("slurm");
    const std::string start = "bash " + std::string(AVT_SOURCE_DIR) + "/tests/app/eval/local_slurm.sh start " +
                              (dir_ / "slurm").string() + " >" + (dir_ / "start.txt").string() + " 2>&1";
    started_ = shell(start) == 0;
    ASSERT_TRUE(started_) << "the local Slurm did not start:\n" << read_text(dir_ / "start.txt");
  }
  void TearDown() override {
    shell("bash " + std::string(AVT_SOURCE_DIR) + "/tests/app/eval/local_slurm.sh stop " + (dir_ / "slurm").string());
  }
  // `avt ARGUMENTS` with the local cluster's SLURM_CONF.
  int avt(const std::string& arguments, const fs::path& log) {
    return shell(". " + (dir_ / "slurm" / "env").string() + " && " + std::string(AVT_BINARY_DIR) + "/bin/avt " +
                 arguments + " >" + log.string() + " 2>&1");
  }
  fs::path dir_;
  bool started_ = false;
};

TEST_F(LocalSlurm, Table2QuickOnThreeShardsMergesToTheUnshardedRun) {
  const fs::path sharded = dir_ / "sharded", plain = dir_ / "plain";
  ASSERT_EQ(avt("experiment table2 --quick --slurm --shards 3 --wait --out " + sharded.string(), dir_ / "slurm.txt"), 0)
      << read_text(dir_ / "slurm.txt") << read_text(sharded / "slurm/logs/merge.log");
  // One job array of three tasks and the merge, each with its log.
  for (const char* log : {"eval_untrained_1.log", "eval_untrained_2.log", "eval_untrained_3.log", "merge.log"})
    EXPECT_TRUE(fs::exists(sharded / "slurm/logs" / log)) << log;
  ASSERT_EQ(avt("experiment table2 --quick --status --out " + sharded.string(), dir_ / "status.txt"), 0);
  EXPECT_NE(read_text(dir_ / "status.txt").find("3 of 3 shards finished"), std::string::npos)
      << read_text(dir_ / "status.txt");

  ASSERT_EQ(avt("experiment table2 --quick --out " + plain.string(), dir_ / "plain.txt"), 0) << read_text(dir_ / "plain.txt");
  const nlohmann::json merged_summary = read_json(sharded / "summary.json");
  ASSERT_TRUE(merged_summary.is_object()) << read_text(dir_ / "slurm.txt");
  EXPECT_EQ(merged_summary["shards"].size(), 3u);
  EXPECT_EQ(untimed(merged_summary), untimed(read_json(plain / "summary.json")));
  int rows = 0;
  for (const auto& entry : fs::directory_iterator(plain)) {
    if (!entry.is_directory()) continue;
    const fs::path row = entry.path().filename();
    ++rows;
    EXPECT_EQ(untimed_rows(sharded / row / "results.csv"), untimed_rows(plain / row / "results.csv")) << row;
    EXPECT_EQ(untimed(read_json(sharded / row / "summary.json")), untimed(read_json(plain / row / "summary.json"))) << row;
  }
  EXPECT_EQ(rows, 15);  // the rows of scenes/experiments/table2.json
}

}  // namespace
