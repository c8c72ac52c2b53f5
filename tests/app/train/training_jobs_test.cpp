// An experiment's training jobs (paper Tables 5 and 6): the recipe keys reach `avt train`'s
// options, and a job counts as finished by its episodes or by its wall budget, never after
// an interruption.
#include "app/train/training_jobs.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/io/input_error.h"

namespace avt {
namespace {

std::vector<TrainingJob> jobs_of(const nlohmann::json& experiment, bool quick = false) {
  JsonReader in(experiment, "table5.json", "$");
  return read_training_jobs(in, "out/x", quick);
}

const nlohmann::json kShippedRecipe = {{"train",
                                        {{{"id", "single"},
                                          {"targets", "single:asteroid_01"},
                                          {"episodes", 600},
                                          {"eps_decay", 150},
                                          {"wall_budget_min", 90},
                                          {"threads", 1}}}}};

TEST(TrainingJobs, TheRecipeKeysReachTheTrainOptions) {
  const TrainOptions o = jobs_of(kShippedRecipe).at(0).options;
  EXPECT_EQ(o.targets, "single:asteroid_01");
  EXPECT_EQ(o.episodes, 600);
  EXPECT_EQ(o.epsilon_decay_episodes, 150);
  EXPECT_DOUBLE_EQ(o.wall_budget_min, 90.0);
  EXPECT_EQ(o.threads, 1);
  EXPECT_EQ(o.out, "out/x/train_single");
}

TEST(TrainingJobs, QuickJobsHaveNoWallBudget) {
  const TrainOptions o = jobs_of(kShippedRecipe, /*quick=*/true).at(0).options;
  EXPECT_EQ(o.wall_budget_min, 0.0);
  EXPECT_EQ(o.max_steps, 300);
}

TEST(TrainingJobs, ABadKeyNamesTheFileAndField) {
  nlohmann::json bad = kShippedRecipe;
  bad["train"][0]["wall_budget_min"] = -1;
  try {
    jobs_of(bad);
    FAIL() << "a negative budget was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("table5.json"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("wall_budget_min"), std::string::npos) << e.what();
  }
}

// A trained row is the model its job selected on validation, as the shipped model was; a quick
// job never validates, so its row is the final model.
TEST(TrainingJobs, ATrainedRowIsTheValidationSelectedModel) {
  const std::vector<TrainingJob> full = jobs_of(kShippedRecipe), quick = jobs_of(kShippedRecipe, true);
  EXPECT_EQ(resolve_trained_agent("dqn:@single", full, "t.json"), "dqn:out/x/train_single/model_selected.avtdqn");
  EXPECT_EQ(resolve_trained_agent("dqn:@single", quick, "t.json"), "dqn:out/x/train_single/model.avtdqn");
  EXPECT_EQ(resolve_trained_agent("pbvs:kcf", full, "t.json"), "pbvs:kcf");
  EXPECT_THROW(resolve_trained_agent("dqn:@other", full, "t.json"), InputError);
}

// The summary a run leaves behind decides whether the experiment reuses it or resumes it.
TEST(TrainingJobs, FinishedByEpisodesOrByBudgetButNotWhenInterrupted) {
  const std::filesystem::path out = std::filesystem::path(testing::TempDir()) / "training_jobs_test";
  std::filesystem::remove_all(out);
  TrainingJob job = jobs_of(kShippedRecipe).at(0);
  job.options.out = out.string();
  EXPECT_FALSE(training_finished(job)) << "no summary yet";

  std::filesystem::create_directories(out);
  const auto write_summary = [&](int episodes, bool by_budget, bool interrupted) {
    std::ofstream(out / "summary.json") << nlohmann::json{{"episodes_done", episodes},
                                                          {"stopped_by_wall_budget", by_budget},
                                                          {"interrupted", interrupted}};
  };
  write_summary(120, false, false);
  EXPECT_FALSE(training_finished(job)) << "short of its episodes, with no budget reached";
  write_summary(531, true, false);
  EXPECT_TRUE(training_finished(job)) << "stopped by its 90-min budget";
  write_summary(600, false, false);
  EXPECT_TRUE(training_finished(job)) << "all its episodes";
  write_summary(531, true, true);
  EXPECT_FALSE(training_finished(job)) << "killed: it resumes";
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace avt
