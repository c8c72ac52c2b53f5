// Sharded evaluations and experiments end to end: shards that merge to exactly the unsharded
// result, resumption of killed runs, and the bad-input exits of --shard and --merge.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/app/avt_command.h"
#include "tests/app/eval/merged_output.h"

namespace {

namespace fs = std::filesystem;
using avt::testing::read_json;
using avt::testing::read_text;
using avt::testing::untimed;
using avt::testing::untimed_rows;

int run(const std::string& arguments, const fs::path& log) { return avt::testing::run_avt(arguments, log); }
fs::path fresh_dir(const std::string& name) { return avt::testing::fresh_dir("shard_" + name); }

// Two targets x three repeats of the random agent: six units dealt to the shards.
const std::string kEval = "eval --agent random --actuator force --targets asteroid_05,capsule_03 --repeats 3 "
                          "--max-steps 40 --seed 2 --out ";
const std::string kTiny = "experiment tiny --folder tests/testdata/experiments --quick --out ";

void expect_same_evaluation(const fs::path& merged, const fs::path& plain) {
  EXPECT_EQ(untimed_rows(merged / "results.csv"), untimed_rows(plain / "results.csv"));
  EXPECT_EQ(untimed(read_json(merged / "summary.json")), untimed(read_json(plain / "summary.json")));
  EXPECT_EQ(read_text(merged / "traces.csv"), read_text(plain / "traces.csv"));
  for (const char* file : {"report.md", "tracking_error.png", "trajectories.png", "ael_by_target.png", "frames.png"})
    EXPECT_TRUE(fs::exists(merged / file)) << file;
  // The per-target action statistics come from the rows' counts, so merging keeps them.
  const auto actions_section = [](const fs::path& report) {
    const std::string md = read_text(report);
    const std::size_t from = md.find("## Actions per target"), to = md.find("## Figures");
    return from == std::string::npos ? std::string() : md.substr(from, to - from);
  };
  EXPECT_FALSE(actions_section(plain / "report.md").empty());
  EXPECT_EQ(actions_section(merged / "report.md"), actions_section(plain / "report.md"));
}

TEST(EvalShards, MergedShardsEqualTheUnshardedRun) {
  const fs::path dir = fresh_dir("eval");
  ASSERT_EQ(run(kEval + (dir / "plain").string(), dir / "plain.txt"), 0) << read_text(dir / "plain.txt");
  for (const char* shard : {"1/2", "2/2"})
    ASSERT_EQ(run(kEval + (dir / "sharded").string() + " --shard " + shard, dir / "shard.txt"), 0)
        << read_text(dir / "shard.txt");
  // Each shard ran only its own three episodes, in its own folder.
  EXPECT_EQ(untimed_rows(dir / "sharded/shards/1-of-2/results.csv").size(), 4u);
  EXPECT_EQ(untimed_rows(dir / "sharded/shards/2-of-2/results.csv").size(), 4u);
  ASSERT_EQ(run(kEval + (dir / "sharded").string() + " --merge", dir / "merge.txt"), 0) << read_text(dir / "merge.txt");
  expect_same_evaluation(dir / "sharded", dir / "plain");
  for (const char* file : {"actions_asteroid_05.png", "actions_capsule_03.png"})
    EXPECT_TRUE(fs::exists(dir / "sharded" / file)) << file;
  const nlohmann::json summary = read_json(dir / "sharded/summary.json");
  ASSERT_EQ(summary["shards"].size(), 2u);
  EXPECT_EQ(summary["shards"][0]["episodes"], 3);
}

TEST(EvalShards, ResumeKeepsTheEpisodesAKilledRunFinished) {
  const fs::path dir = fresh_dir("resume");
  const fs::path out = dir / "out";
  ASSERT_EQ(run(kEval + out.string(), dir / "first.txt"), 0);
  const std::vector<std::string> complete = untimed_rows(out / "results.csv");
  // What a kill after four episodes leaves: a .part.csv with four rows, no summary.
  {
    std::ifstream in(out / "results.csv");
    std::ofstream part(out / "results.part.csv");
    std::string line;
    for (int k = 0; k < 5 && std::getline(in, line); ++k) part << line << '\n';
  }
  fs::remove(out / "results.csv");
  fs::remove(out / "summary.json");
  ASSERT_EQ(run(kEval + out.string() + " --resume", dir / "second.txt"), 0) << read_text(dir / "second.txt");
  // The three plotted episodes rerun; the fourth is kept.
  EXPECT_NE(read_text(dir / "second.txt").find("kept 1 finished episode"), std::string::npos)
      << read_text(dir / "second.txt");
  EXPECT_EQ(untimed_rows(out / "results.csv"), complete);  // action counts included
  EXPECT_FALSE(fs::exists(out / "results.part.csv"));
}

TEST(EvalShards, BadShardSpecsExitWithTwo) {
  const fs::path dir = fresh_dir("bad");
  for (const char* shard : {"3/2", "0/2", "x", "1/0", "2"}) {
    EXPECT_EQ(run(kEval + (dir / "out").string() + " --shard " + shard, dir / "log.txt"), 2) << shard;
    EXPECT_NE(read_text(dir / "log.txt").find("--shard"), std::string::npos) << read_text(dir / "log.txt");
  }
}

TEST(EvalShards, MergeWithAMissingShardNamesItAndExitsWithTwo) {
  const fs::path dir = fresh_dir("missing");
  ASSERT_EQ(run(kEval + (dir / "out").string() + " --shard 1/2", dir / "log.txt"), 0);
  EXPECT_EQ(run(kEval + (dir / "out").string() + " --merge", dir / "merge.txt"), 2);
  EXPECT_NE(read_text(dir / "merge.txt").find("2-of-2"), std::string::npos) << read_text(dir / "merge.txt");
  EXPECT_FALSE(fs::exists(dir / "out" / "results.csv"));
  // No shards at all.
  EXPECT_EQ(run(kEval + (dir / "none").string() + " --merge", dir / "none.txt"), 2);
}

TEST(EvalShards, MergeRejectsShardsRunWithOtherOptions) {
  const fs::path dir = fresh_dir("mixed");
  ASSERT_EQ(run(kEval + (dir / "out").string() + " --shard 1/2", dir / "a.txt"), 0);
  const std::string other_seed = "eval --agent random --actuator force --targets asteroid_05,capsule_03 --repeats 3 "
                                 "--max-steps 40 --seed 3 --out ";
  ASSERT_EQ(run(other_seed + (dir / "out").string() + " --shard 2/2", dir / "b.txt"), 0);
  EXPECT_EQ(run(kEval + (dir / "out").string() + " --merge", dir / "merge.txt"), 2);
  EXPECT_NE(read_text(dir / "merge.txt").find("2-of-2"), std::string::npos) << read_text(dir / "merge.txt");
  // Shards of different N in one folder.
  ASSERT_EQ(run(kEval + (dir / "out").string() + " --shard 1/3", dir / "c.txt"), 0);
  EXPECT_EQ(run(kEval + (dir / "out").string() + " --merge", dir / "merge2.txt"), 2);
  EXPECT_NE(read_text(dir / "merge2.txt").find("mixes shards"), std::string::npos) << read_text(dir / "merge2.txt");
}

TEST(ExperimentShards, MergedShardsEqualTheUnshardedExperiment) {
  const fs::path dir = fresh_dir("experiment");
  ASSERT_EQ(run(kTiny + (dir / "plain").string(), dir / "plain.txt"), 0) << read_text(dir / "plain.txt");
  for (const char* shard : {"1/3", "2/3", "3/3"})
    ASSERT_EQ(run(kTiny + (dir / "sharded").string() + " --shard " + shard, dir / "shard.txt"), 0)
        << read_text(dir / "shard.txt");
  // Before the merge, --status reports all three shards finished.
  ASSERT_EQ(run(kTiny + (dir / "sharded").string() + " --status", dir / "status.txt"), 0);
  EXPECT_NE(read_text(dir / "status.txt").find("3 of 3 shards finished"), std::string::npos)
      << read_text(dir / "status.txt");
  ASSERT_EQ(run(kTiny + (dir / "sharded").string() + " --merge", dir / "merge.txt"), 0) << read_text(dir / "merge.txt");
  EXPECT_EQ(untimed(read_json(dir / "sharded/summary.json")), untimed(read_json(dir / "plain/summary.json")));
  for (const char* row : {"00_random_force_none", "01_oracle_velocity_none"})
    expect_same_evaluation(dir / "sharded" / row, dir / "plain" / row);
  // The study row ran whole in one shard and is copied as it is.
  const fs::path study = "02_random_position_none";
  EXPECT_EQ(read_text(dir / "sharded" / study / "motion_actions.csv"), read_text(dir / "plain" / study / "motion_actions.csv"));
  EXPECT_TRUE(fs::exists(dir / "sharded/report.md"));
}

TEST(ExperimentShards, ARequeuedShardReusesFinishedRowsAndResumesTheCutOne) {
  const fs::path dir = fresh_dir("requeue");
  ASSERT_EQ(run(kTiny + (dir / "plain").string(), dir / "plain.txt"), 0) << read_text(dir / "plain.txt");
  const fs::path out = dir / "sharded";
  for (const char* shard : {"1/2", "2/2"})
    ASSERT_EQ(run(kTiny + out.string() + " --shard " + shard, dir / "first.txt"), 0) << read_text(dir / "first.txt");
  // What preemption leaves in shard 1's second row: no marker, no summary, and a .part.csv
  // whose last line was cut mid-write.
  const fs::path cut = out / "shards/1-of-2/01_oracle_velocity_none";
  const std::string csv = read_text(cut / "results.csv");
  std::size_t keep = csv.find('\n');               // the header
  for (int k = 0; k < 3; ++k) keep = csv.find('\n', keep + 1);  // its three episodes (two are traced)
  {
    std::ofstream part(cut / "results.part.csv");
    part << csv.substr(0, keep + 1) << "station_03,0,12";  // a line the kill cut off
  }
  for (const char* file : {"results.csv", "summary.json", "shard.json"}) fs::remove(cut / file);
  ASSERT_EQ(run(kTiny + out.string() + " --shard 1/2", dir / "requeued.txt"), 0) << read_text(dir / "requeued.txt");
  const std::string log = read_text(dir / "requeued.txt");
  EXPECT_NE(log.find("reusing"), std::string::npos) << log;  // row 00 and the study row
  EXPECT_NE(log.find("kept 1 finished episode"), std::string::npos) << log;  // the first is traced: rerun
  ASSERT_EQ(run(kTiny + out.string() + " --merge", dir / "merge.txt"), 0) << read_text(dir / "merge.txt");
  EXPECT_EQ(untimed(read_json(out / "summary.json")), untimed(read_json(dir / "plain/summary.json")));
  EXPECT_EQ(untimed_rows(out / "01_oracle_velocity_none/results.csv"),
            untimed_rows(dir / "plain/01_oracle_velocity_none/results.csv"));
}

TEST(ExperimentShards, StatusShowsUnfinishedShards) {
  const fs::path dir = fresh_dir("status");
  ASSERT_EQ(run(kTiny + (dir / "out").string() + " --shard 2/3", dir / "shard.txt"), 0);
  ASSERT_EQ(run(kTiny + (dir / "out").string() + " --status", dir / "status.txt"), 0);
  const std::string status = read_text(dir / "status.txt");
  EXPECT_NE(status.find("shard 2-of-3"), std::string::npos) << status;
  EXPECT_NE(status.find("1 of 3 shards finished"), std::string::npos) << status;
  EXPECT_EQ(run(kTiny + (dir / "out").string() + " --merge", dir / "merge.txt"), 2);
  EXPECT_NE(read_text(dir / "merge.txt").find("1-of-3"), std::string::npos) << read_text(dir / "merge.txt");
}

TEST(ExperimentShards, MergeRejectsShardsOfAnotherExperimentFile) {
  const fs::path dir = fresh_dir("other");
  const std::string other = "experiment tiny_other --folder tests/testdata/experiments --quick --out ";
  for (const char* shard : {"1/2", "2/2"}) ASSERT_EQ(run(other + (dir / "out").string() + " --shard " + shard, dir / "a.txt"), 0);
  EXPECT_EQ(run(kTiny + (dir / "out").string() + " --merge", dir / "merge.txt"), 2);
  EXPECT_NE(read_text(dir / "merge.txt").find("different experiment"), std::string::npos) << read_text(dir / "merge.txt");
}

TEST(ExperimentShards, AShardDoesNotEvaluateBeforeTheTrainingItNeeds) {
  const fs::path dir = fresh_dir("trained");
  const std::string trained = "experiment tiny_trained --folder tests/testdata/experiments --quick --out ";
  // Training job 0 is shard 1's; shard 2 evaluates dqn:@t, which is not trained yet.
  EXPECT_EQ(run(trained + (dir / "out").string() + " --shard 2/2", dir / "log.txt"), 2);
  const std::string log = read_text(dir / "log.txt");
  EXPECT_NE(log.find("needs training \"t\""), std::string::npos) << log;
  EXPECT_NE(log.find("--train-job t"), std::string::npos) << log;
  EXPECT_EQ(run(trained + (dir / "out").string() + " --train-job nope", dir / "nope.txt"), 2);
  EXPECT_EQ(run(trained + (dir / "out").string() + " --row-group nope", dir / "nope.txt"), 2);
  EXPECT_EQ(run(trained + (dir / "out").string() + " --merge --shard 1/2", dir / "both.txt"), 2);
  // Slurm's options without --slurm.
  EXPECT_EQ(run(trained + (dir / "out").string() + " --shards 3", dir / "shards.txt"), 2);
  EXPECT_NE(read_text(dir / "shards.txt").find("--shard K/N"), std::string::npos) << read_text(dir / "shards.txt");
}

TEST(ExperimentSlurm, DryRunPrintsADependencyOrderedPlan) {
  const fs::path dir = fresh_dir("dry");
  ASSERT_EQ(run("experiment table5 --slurm --dry-run --shards 3 --partition gpu --time 2:00:00 --out " +
                    (dir / "out").string(), dir / "plan.txt"), 0);
  const std::string plan = read_text(dir / "plan.txt");
  // Training first; its rows' array after it; the untrained rows at once; the merge last.
  const std::size_t train = plan.find("1. train_single"), untrained = plan.find("2. eval_untrained"),
                    trained = plan.find("3. eval_single"), merge = plan.find("4. merge");
  ASSERT_NE(train, std::string::npos) << plan;
  ASSERT_NE(merge, std::string::npos) << plan;
  EXPECT_LT(train, untrained);
  EXPECT_LT(untrained, trained);
  EXPECT_LT(trained, merge);
  EXPECT_NE(plan.find("after train_single"), std::string::npos) << plan;
  EXPECT_NE(plan.find("after eval_untrained, eval_single"), std::string::npos) << plan;
  EXPECT_NE(plan.find("#SBATCH --array=1-3"), std::string::npos);
  EXPECT_NE(plan.find("#SBATCH --partition=gpu"), std::string::npos);
  EXPECT_NE(plan.find("#SBATCH --time=2:00:00"), std::string::npos);
  EXPECT_NE(plan.find("#SBATCH --requeue"), std::string::npos);
  EXPECT_NE(plan.find("--shard ${SLURM_ARRAY_TASK_ID}/3 --row-group 'single'"), std::string::npos) << plan;
  EXPECT_NE(plan.find("--dependency=afterok"), std::string::npos) << plan;
  // A dry run writes nothing.
  EXPECT_FALSE(fs::exists(dir / "out"));
}

}  // namespace

// Every committed experiment file reads and plans, trainings included, so a key the readers
// reject (a recipe field, say) fails here and not hours into a cluster run.
TEST(ExperimentFiles, EveryCommittedExperimentPlans) {
  const fs::path dir = fresh_dir("every");
  int planned = 0;
  for (const auto& entry : fs::directory_iterator("scenes/experiments")) {
    const std::string name = entry.path().stem().string();
    if (entry.path().extension() != ".json" || name == "base") continue;
    const fs::path log = dir / (name + ".txt");
    EXPECT_EQ(run("experiment " + name + " --slurm --dry-run --out " + (dir / name).string(), log), 0) << read_text(log);
    ++planned;
  }
  EXPECT_GE(planned, 5);
}
