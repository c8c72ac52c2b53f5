// `avt train` end to end: a short training that beats random, a killed run that resumes, and
// bad checkpoints that exit 2 with a message naming the file.
#include <gtest/gtest.h>

#include "tests/app/avt_command.h"
#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "agents/dqn/checkpoint_file.h"
#include "agents/dqn/q_model.h"

namespace avt {
namespace {

namespace fs = std::filesystem;

const std::string kStillScene = std::string(AVT_SOURCE_DIR) + "/tests/testdata/dqn/still_target.json";

int run(const std::string& arguments, const fs::path& log) { return avt::testing::run_avt(arguments, log); }
std::string read(const fs::path& path) { return avt::testing::read_text(path); }
fs::path fresh_dir(const std::string& name) { return avt::testing::fresh_dir("train_" + name); }

// A small, fast training on the still-target scene (32 px, one update per step).
std::string small_training(const fs::path& out, int episodes) {
  return "train --targets scene --scene " + kStillScene + " --episodes " + std::to_string(episodes) +
         " --initial 300 --replay 4000 --max-steps 60 --resolution 32 --update-every 1 --eps-decay " +
         std::to_string(episodes / 2) + " --lr 0.001 --target-update 2 --checkpoint-every 2 --eval-every 0 "
         "--threads 1 --quiet --out " + out.string();
}

// Mean return of `agent` over fixed seeds of the still-target scene.
double mean_return(const std::string& agent, const fs::path& dir, int episodes) {
  fs::create_directories(dir);
  double sum = 0;
  for (int seed = 100; seed < 100 + episodes; ++seed) {
    const fs::path out = dir / ("run_" + std::to_string(seed));
    EXPECT_EQ(run("run " + kStillScene + " --agent " + agent + " --seed " + std::to_string(seed) +
                      " --no-video --out " + out.string(),
                  dir / "run.txt"),
              0)
        << read(dir / "run.txt");
    sum += nlohmann::json::parse(read(out / "summary.json"))["return"].get<double>();
  }
  return sum / episodes;
}

int data_rows(const fs::path& csv) {
  std::ifstream in(csv);
  int n = -1;  // the header
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(TrainCommand, ShortTrainingOnANearlyStillTargetBeatsRandom) {
  const fs::path dir = fresh_dir("beats_random");
  ASSERT_EQ(run(small_training(dir / "run", 12), dir / "train.txt"), 0) << read(dir / "train.txt");
  for (const char* file : {"model.avtdqn", "checkpoint.avtdqn", "log.csv", "curves.png", "summary.json", "command.txt"})
    EXPECT_TRUE(fs::exists(dir / "run" / file)) << file;
  EXPECT_EQ(data_rows(dir / "run" / "log.csv"), 12);
  // Random walks off (about -200 over 60 steps); the learnt policy stays near r* (about +20).
  const double learnt = mean_return("dqn:" + (dir / "run" / "model.avtdqn").string(), dir / "dqn", 4);
  const double random = mean_return("random", dir / "random", 4);
  EXPECT_GT(learnt, random + 100) << "dqn " << learnt << " vs random " << random;
}

TEST(TrainCommand, EveryLearnerExtensionTogetherStillLearns) {
  // Double DQN, the dueling head, 3-step returns, prioritized replay, random shifts, the
  // photometric jitter and the auxiliary p_C_T head at once.
  const fs::path dir = fresh_dir("extensions");
  ASSERT_EQ(run(small_training(dir / "run", 12) + " --double --dueling --n-step 3 --per --augment-shift 2 "
                "--augment-brightness 0.3 --augment-noise 0.02 --aux-position 1",
                dir / "train.txt"),
            0)
      << read(dir / "train.txt");
  EXPECT_NE(read(dir / "run" / "command.txt").find("--double --dueling --n-step 3 --per"), std::string::npos);
  const double learnt = mean_return("dqn:" + (dir / "run" / "model.avtdqn").string(), dir / "dqn", 4);
  const double random = mean_return("random", dir / "random", 4);
  EXPECT_GT(learnt, random + 100) << "dqn " << learnt << " vs random " << random;
}

TEST(TrainCommand, AStudentOfTheDiscreteOracleLearnsItsChoicesFromImages) {
  // DAgger: the teacher flies the first episodes, the student the last; every label is the
  // teacher's, under randomised perturbations and sky.
  const fs::path dir = fresh_dir("student");
  ASSERT_EQ(run(small_training(dir / "run", 10) + " --teacher oracle:discrete --randomise all --eps-start 0.05 "
                "--eps-end 0.05",
                dir / "train.txt"),
            0)
      << read(dir / "train.txt");
  EXPECT_NE(read(dir / "run" / "command.txt").find("--teacher oracle:discrete"), std::string::npos);
  const nlohmann::json header = read_checkpoint_file(dir / "run" / "model.avtdqn").header;
  EXPECT_NE(header["info"]["trained_by"].get<std::string>().find("oracle:discrete"), std::string::npos);
  const double learnt = mean_return("dqn:" + (dir / "run" / "model.avtdqn").string(), dir / "dqn", 4);
  const double random = mean_return("random", dir / "random", 4);
  EXPECT_GT(learnt, random + 100) << "student " << learnt << " vs random " << random;
}

TEST(TrainCommand, ATeacherThatOnlyGuidesExplorationLeavesADqnOfReturns) {
  // --teacher-loss td: the oracle flies part of the episodes, but the network learns by TD from
  // the flown actions and their rewards (prioritized replay allowed), so its outputs are returns.
  const fs::path dir = fresh_dir("guided");
  ASSERT_EQ(run(small_training(dir / "run", 10) + " --teacher oracle:discrete --teacher-loss td --per", dir / "train.txt"), 0)
      << read(dir / "train.txt");
  EXPECT_NE(read(dir / "run" / "command.txt").find("--teacher-loss td"), std::string::npos);
  const nlohmann::json header = read_checkpoint_file(dir / "run" / "model.avtdqn").header;
  EXPECT_NE(header["info"]["trained_by"].get<std::string>().find("DQN by TD"), std::string::npos) << header["info"];
  const double learnt = mean_return("dqn:" + (dir / "run" / "model.avtdqn").string(), dir / "dqn", 4);
  const double random = mean_return("random", dir / "random", 4);
  EXPECT_GT(learnt, random + 100) << "guided dqn " << learnt << " vs random " << random;
  // A loss without a teacher is refused, not ignored.
  EXPECT_EQ(run(small_training(dir / "alone", 2) + " --teacher-loss td", dir / "alone.txt"), 2);
  EXPECT_NE(read(dir / "alone.txt").find("--teacher"), std::string::npos) << read(dir / "alone.txt");
}

TEST(TrainCommand, AGuidedRunResumesAsADqnOfReturns) {
  // --resume under --teacher-loss td carries the log on from the checkpoint's episode, and the
  // resumed model still says it learnt by TD, not by imitation of the teacher.
  const fs::path dir = fresh_dir("guided_resume");
  const std::string guided = " --teacher oracle:discrete --teacher-loss td --teacher-end 0.5";
  ASSERT_EQ(run(small_training(dir / "run", 4) + guided, dir / "first.txt"), 0) << read(dir / "first.txt");
  ASSERT_EQ(run(small_training(dir / "run", 6) + guided + " --resume", dir / "second.txt"), 0) << read(dir / "second.txt");
  EXPECT_EQ(data_rows(dir / "run" / "log.csv"), 6);
  const nlohmann::json header = read_checkpoint_file(dir / "run" / "model.avtdqn").header;
  EXPECT_EQ(header["info"]["episodes"], 6) << header["info"];
  EXPECT_NE(header["info"]["trained_by"].get<std::string>().find("DQN by TD"), std::string::npos) << header["info"];
}

TEST(TrainCommand, InitStartsARunFromAnotherRunsNetwork) {
  // --init loads a trained network into a fresh run: with a learning rate too small to move it,
  // the new model flies exactly as the one it started from. Another network shape exits 2.
  const fs::path dir = fresh_dir("init");
  ASSERT_EQ(run(small_training(dir / "base", 10), dir / "base.txt"), 0) << read(dir / "base.txt");
  const std::string base_model = (dir / "base" / "model.avtdqn").string();
  std::string tuning = small_training(dir / "tuned", 1) + " --init " + base_model;
  tuning.replace(tuning.find("--lr 0.001"), 10, "--lr 1e-8");
  ASSERT_EQ(run(tuning, dir / "tuned.txt"), 0) << read(dir / "tuned.txt");
  EXPECT_NE(read(dir / "tuned" / "command.txt").find("--init " + base_model), std::string::npos);
  const double base = mean_return("dqn:" + base_model, dir / "base_runs", 3);
  const double tuned = mean_return("dqn:" + (dir / "tuned" / "model.avtdqn").string(), dir / "tuned_runs", 3);
  EXPECT_NEAR(tuned, base, 1e-6);
  std::string other_shape = small_training(dir / "other", 1) + " --init " + base_model;
  other_shape.replace(other_shape.find("--resolution 32"), 15, "--resolution 48");
  EXPECT_EQ(run(other_shape, dir / "other.txt"), 2);
  EXPECT_NE(read(dir / "other.txt").find(base_model), std::string::npos) << read(dir / "other.txt");
}

TEST(TrainCommand, ATeacherWithoutDiscreteActionsOrWithPrioritizedReplayExitsTwo) {
  const fs::path dir = fresh_dir("bad_teacher");
  // The PID oracle in velocity mode flies continuous commands: nothing to label the 11 actions
  // with (in position mode its servo picks among them, and it may teach).
  EXPECT_EQ(run(small_training(dir / "pid", 2) + " --actuator velocity --teacher oracle", dir / "pid.txt"), 2)
      << read(dir / "pid.txt");
  EXPECT_NE(read(dir / "pid.txt").find("--teacher"), std::string::npos) << read(dir / "pid.txt");
  EXPECT_EQ(run(small_training(dir / "per", 2) + " --teacher oracle:discrete --per", dir / "per.txt"), 2);
  EXPECT_NE(read(dir / "per.txt").find("--per"), std::string::npos) << read(dir / "per.txt");
  EXPECT_EQ(run(small_training(dir / "unknown", 2) + " --teacher nobody", dir / "unknown.txt"), 2);
  // A teacher's share without a teacher is refused, not silently ignored.
  EXPECT_EQ(run(small_training(dir / "share", 2) + " --teacher-end 0.2", dir / "share.txt"), 2);
  EXPECT_NE(read(dir / "share.txt").find("--teacher"), std::string::npos) << read(dir / "share.txt");
}

TEST(TrainCommand, TheRecurrentTd3WritesAFlyableModelAndResumes) {
  // --learner rtd3 in velocity actuation: validation selects a .avtrtd3 file, rtd3:PATH flies
  // it, and --resume carries the log on from the checkpoint's episode.
  const fs::path dir = fresh_dir("rtd3");
  std::string command = small_training(dir / "run", 4) +
                        " --learner rtd3 --actuator velocity --history 2 --batch 8 --validate asteroid_01 "
                        "--eval-max-steps 20";
  command.replace(command.find("--eval-every 0"), 14, "--eval-every 2");
  ASSERT_EQ(run(command, dir / "train.txt"), 0) << read(dir / "train.txt");
  for (const char* file : {"model.avtrtd3", "model_selected.avtrtd3", "checkpoint.avtrtd3", "log.csv", "eval.csv",
                           "selection.json", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "run" / file)) << file;
  EXPECT_EQ(data_rows(dir / "run" / "eval.csv"), 2);
  EXPECT_NE(read(dir / "run" / "command.txt").find("--learner rtd3"), std::string::npos);
  const nlohmann::json header = read_checkpoint_file(dir / "run" / "model.avtrtd3").header;
  EXPECT_EQ(header["kind"], "rtd3-model");
  EXPECT_EQ(header["trained_for"]["actuator"], "velocity");
  // The model flies in the scene it was trained for, and is refused in another actuator's.
  nlohmann::json velocity_scene = nlohmann::json::parse(read(kStillScene));
  velocity_scene["chaser"] = {{"actuator", "velocity"}};
  velocity_scene["targets"][0]["mesh_path"] = std::string(AVT_SOURCE_DIR) + "/tests/testdata/box.obj";
  std::ofstream(dir / "velocity.json") << velocity_scene.dump();
  EXPECT_EQ(run("run " + (dir / "velocity.json").string() + " --agent rtd3:" + (dir / "run" / "model.avtrtd3").string() +
                    " --no-video --out " + (dir / "fly").string(),
                dir / "fly.txt"),
            0)
      << read(dir / "fly.txt");
  EXPECT_EQ(run("run " + kStillScene + " --agent rtd3:" + (dir / "run" / "model.avtrtd3").string() +
                    " --no-video --out " + (dir / "refused").string(),
                dir / "refused.txt"),
            2)
      << read(dir / "refused.txt");
  command.replace(command.find("--episodes 4"), 12, "--episodes 6");
  ASSERT_EQ(run(command + " --resume", dir / "resume.txt"), 0) << read(dir / "resume.txt");
  EXPECT_EQ(data_rows(dir / "run" / "log.csv"), 6);
  EXPECT_EQ(nlohmann::json::parse(read(dir / "run" / "summary.json"))["episodes_done"], 6);
}

TEST(TrainCommand, TheRecurrentTd3RefusesWhatItCannotLearnFromWithExitTwo) {
  const fs::path dir = fresh_dir("rtd3_refused");
  const std::string base = small_training(dir / "run", 2) + " --learner rtd3 --actuator velocity";
  const std::pair<std::string, std::string> cases[] = {
      {" --teacher oracle:discrete", "--teacher"}, {" --per", "--per"}, {" --n-step 3", "--n-step"},
      {" --input color", "--input"}, {" --double", "--double"}};
  for (const auto& [flags, field] : cases) {
    const fs::path log = dir / "refused.txt";
    EXPECT_EQ(run(base + flags, log), 2) << flags << ": " << read(log);
    EXPECT_NE(read(log).find(field), std::string::npos) << read(log);
  }
  // A side the encoder cannot halve four times is named by its flag, not the file's field.
  std::string odd_side = base;
  odd_side.replace(odd_side.find("--resolution 32"), 15, "--resolution 40");
  EXPECT_EQ(run(odd_side, dir / "side.txt"), 2) << read(dir / "side.txt");
  EXPECT_NE(read(dir / "side.txt").find("--resolution"), std::string::npos) << read(dir / "side.txt");
}

TEST(TrainCommand, ValidationUsesTrainingTargetsWithTheirOwnSeedsAndSelectsAModel) {
  const fs::path dir = fresh_dir("validation");
  // A held-out target is refused before any work.
  std::string bad = small_training(dir / "bad", 4) + " --validate capsule_03";
  bad.replace(bad.find("--eval-every 0"), 14, "--eval-every 2");
  EXPECT_EQ(run(bad, dir / "bad.txt"), 2);
  EXPECT_NE(read(dir / "bad.txt").find("held-out"), std::string::npos) << read(dir / "bad.txt");
  std::string command = small_training(dir / "run", 4) + " --validate asteroid_01,rocket_01 --eval-max-steps 20";
  command.replace(command.find("--eval-every 0"), 14, "--eval-every 2");
  ASSERT_EQ(run(command, dir / "train.txt"), 0) << read(dir / "train.txt");
  EXPECT_TRUE(fs::exists(dir / "run" / "model_selected.avtdqn"));
  const nlohmann::json selection = nlohmann::json::parse(read(dir / "run" / "selection.json"));
  EXPECT_TRUE(selection["selected"]["episode"] == 2 || selection["selected"]["episode"] == 4);
  // Validation episodes ran on the named training targets, with seeds no protocol uses.
  std::ifstream results(dir / "run" / "eval" / "ep0002" / "results.csv");
  std::string line;
  std::getline(results, line);
  int rows = 0;
  for (; std::getline(results, line); ++rows) {
    EXPECT_TRUE(line.rfind("asteroid_01,", 0) == 0 || line.rfind("rocket_01,", 0) == 0) << line;
    const unsigned long long seed = std::stoull(line.substr(line.find(',', line.find(',') + 1) + 1));
    EXPECT_GE(seed, 900001ULL * 1000003ULL) << line;
  }
  EXPECT_EQ(rows, 2);
}

TEST(TrainCommand, AWallClockBudgetEndsTheRunWithAValidatedModel) {
  // A budget far below one episode's cost: the run stops after its first episode, as a finished
  // run (not interrupted), and that episode's model is validated and selected.
  const fs::path dir = fresh_dir("budget");
  std::string command = small_training(dir / "run", 12) + " --validate asteroid_01 --eval-max-steps 10 --wall-budget-min 0.0001";
  command.replace(command.find("--eval-every 0"), 14, "--eval-every 5");
  ASSERT_EQ(run(command, dir / "train.txt"), 0) << read(dir / "train.txt");
  const nlohmann::json summary = nlohmann::json::parse(read(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["episodes_done"], 1);
  EXPECT_EQ(summary["stopped_by_wall_budget"], true);
  EXPECT_EQ(summary["interrupted"], false);
  EXPECT_EQ(summary["selected_by_validation"]["episode"], 1);
  EXPECT_TRUE(fs::exists(dir / "run" / "model_selected.avtdqn"));
}

TEST(TrainCommand, ResumeContinuesAKilledRun) {
  const fs::path dir = fresh_dir("resume");
  const fs::path out = dir / "run";
  // Start a long run, kill it hard once its first checkpoint is on disk.
  const std::string command = std::string(AVT_BINARY_DIR) + "/bin/avt " + small_training(out, 1000) + " >" +
                              (dir / "first.txt").string() + " 2>&1 & echo $! >" + (dir / "pid").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  // No time limit of our own: a slow machine (or a sanitizer build) only waits longer, and a
  // run that dies before its first checkpoint ends the wait; ctest's timeout catches a hang.
  const pid_t pid = std::stoi(read(dir / "pid"));
  while (!fs::exists(out / "checkpoint.avtdqn") && kill(pid, 0) == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // Killed as soon as a checkpoint exists, wherever the run is: checkpoints are renamed into
  // place whole, so any moment must do.
  kill(pid, SIGKILL);
  ASSERT_TRUE(fs::exists(out / "checkpoint.avtdqn")) << read(dir / "first.txt");
  // The checkpoint is whole, and --resume carries on from its episode to the new total.
  const int done = read_checkpoint_file(out / "checkpoint.avtdqn").header["state"]["episode"];
  EXPECT_GE(done, 2);
  ASSERT_EQ(run(small_training(out, done + 2) + " --resume", dir / "second.txt"), 0) << read(dir / "second.txt");
  EXPECT_EQ(data_rows(out / "log.csv"), done + 2);
  std::ifstream log(out / "log.csv");
  std::string line;
  std::getline(log, line);
  for (int episode = 0; std::getline(log, line); ++episode) EXPECT_EQ(std::stoi(line), episode) << line;
  EXPECT_EQ(nlohmann::json::parse(read(out / "summary.json"))["episodes_done"], done + 2);
}

TEST(TrainCommand, CorruptOrWrongShapedCheckpointsExitTwoNamingTheFile) {
  const fs::path dir = fresh_dir("bad_checkpoint");
  NetworkSpec spec;
  spec.resolution_px = 32;
  QModel(spec, 1).save(dir / "good.avtdqn", {});
  // Corrupt: one byte flipped in the middle.
  std::string bytes = read(dir / "good.avtdqn");
  bytes[bytes.size() / 2] ^= 0x20;
  std::ofstream(dir / "corrupt.avtdqn", std::ios::binary) << bytes;
  // Wrong shape: a whole file whose header describes a 64 px network around 32 px weights.
  CheckpointFile file = read_checkpoint_file(dir / "good.avtdqn");
  file.header["network"]["resolution_px"] = 64;
  write_checkpoint_file(dir / "wrong_shape.avtdqn", file);
  const std::pair<std::string, std::string> cases[] = {
      {"corrupt.avtdqn", "checksum"}, {"wrong_shape.avtdqn", "shape"}, {"missing.avtdqn", "cannot open"}};
  for (const auto& [name, why] : cases) {
    const std::string path = (dir / name).string();
    EXPECT_EQ(run("run " + kStillScene + " --agent dqn:" + path + " --no-video --out " + (dir / "out").string(),
                  dir / "run.txt"),
              2)
        << name;
    const std::string message = read(dir / "run.txt");
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(why), std::string::npos) << message;
    EXPECT_EQ(run("eval --agent dqn:" + path + " --quick --targets capsule_03 --out " + (dir / "eval").string(),
                  dir / "eval.txt"),
              2)
        << name;
    EXPECT_NE(read(dir / "eval.txt").find(path), std::string::npos);
  }
  // Resuming from a model file (not a training checkpoint) is refused the same way.
  fs::create_directories(dir / "resume");
  fs::copy_file(dir / "good.avtdqn", dir / "resume" / "checkpoint.avtdqn");
  EXPECT_EQ(run(small_training(dir / "resume", 4) + " --resume", dir / "resume.txt"), 2) << read(dir / "resume.txt");
  EXPECT_NE(read(dir / "resume.txt").find("not a training checkpoint"), std::string::npos) << read(dir / "resume.txt");
}

}  // namespace
}  // namespace avt
