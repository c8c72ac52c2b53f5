// End-to-end tests of the `avt` command line: each test runs build/bin/avt as a child process
// and checks its exit code, its messages and the files it writes (video.mp4 through ffprobe).
// Scenes use the mesh tests/testdata/box.obj only, never the generated library models.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "engine/scene/scene_json.h"

namespace fs = std::filesystem;

namespace {

const std::string kAvt = AVT_BINARY_DIR "/bin/avt";
const fs::path kSourceDir = AVT_SOURCE_DIR;
const std::string kData = "tests/testdata/cli/";  // relative to the source dir (the working dir)

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, separator)) cells.push_back(cell);
  if (!line.empty() && line.back() == separator) cells.emplace_back();
  return cells;
}

std::vector<std::string> read_lines(const fs::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// trajectory.csv read by column name: rows[i].at("chaser_z_m").
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  double number(std::size_t row, const std::string& column) const { return std::stod(rows.at(row).at(column)); }
};

Csv read_csv(const fs::path& path) {
  Csv csv;
  const std::vector<std::string> lines = read_lines(path);
  if (lines.empty()) return csv;
  csv.header = split(lines[0], ',');
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> cells = split(lines[i], ',');
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < cells.size() && c < csv.header.size(); ++c) row[csv.header[c]] = cells[c];
    csv.rows.push_back(row);
  }
  return csv;
}

// Runs a shell command (ffprobe) and returns its stdout.
std::string shell_output(const std::string& command) {
  std::string output;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
  pclose(pipe);
  return output;
}

struct VideoProbe {
  std::string codec;
  int frames = -1;
};

// Decodes every frame of the first video stream: codec name and the frames actually read.
VideoProbe probe_video(const fs::path& video) {
  const std::string out = shell_output(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,codec_name "
      "-of csv=p=0 '" + video.string() + "' 2>/dev/null");
  VideoProbe probe;
  const std::vector<std::string> cells = split(out.substr(0, out.find('\n')), ',');
  if (cells.size() == 2) {
    probe.codec = cells[0];
    try {
      probe.frames = std::stoi(cells[1]);
    } catch (const std::exception&) {
      probe.frames = -1;
    }
  }
  return probe;
}

// One avt child process with stdout and stderr captured to files.
class AvtProcess {
 public:
  struct Options {
    std::vector<std::pair<std::string, std::string>> env;  // extra environment variables
    std::optional<fs::path> working_dir;                    // default: the test's (the source dir)
  };

  AvtProcess(const std::vector<std::string>& args, const fs::path& capture_dir, const Options& options)
      : stdout_path_(capture_dir / "stdout.txt"), stderr_path_(capture_dir / "stderr.txt") {
    fs::create_directories(capture_dir);
    pid_ = fork();
    if (pid_ == 0) {
      const int out = open(stdout_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (out < 0 || err < 0) _exit(127);
      dup2(out, STDOUT_FILENO);
      dup2(err, STDERR_FILENO);
      for (const auto& [name, value] : options.env) setenv(name.c_str(), value.c_str(), 1);
      if (options.working_dir && chdir(options.working_dir->c_str()) != 0) _exit(127);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(kAvt.c_str()));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(kAvt.c_str(), argv.data());
      _exit(127);
    }
  }
  ~AvtProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait();
    }
  }

  void signal(int signal_number) const { kill(pid_, signal_number); }

  // Exit code; 128 + signal if the child was killed by a signal; -1 on timeout (child killed).
  int wait(double timeout_s = 60) {
    if (waited_) return code_;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int status = 0;
    while (true) {
      const pid_t r = waitpid(pid_, &status, WNOHANG);
      if (r == pid_) break;
      if (r < 0) return code_ = -2;
      if (std::chrono::steady_clock::now() > deadline) {
        kill(pid_, SIGKILL);
        waitpid(pid_, &status, 0);
        waited_ = true;
        return code_ = -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    waited_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return code_;
  }

  std::string out() const { return read_text(stdout_path_); }
  std::string err() const { return read_text(stderr_path_); }

 private:
  fs::path stdout_path_, stderr_path_;
  pid_t pid_ = -1;
  bool waited_ = false;
  int code_ = -1;
};

nlohmann::json read_json(const fs::path& path) { return nlohmann::json::parse(read_text(path)); }

// Files still carrying a temporary ".part" name.
std::vector<std::string> partial_files(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".part") != std::string::npos)
      found.push_back(entry.path().filename().string());
  return found;
}

struct Result {
  int code;
  std::string out;
  std::string err;
};

// A fresh temporary folder per test, removed afterwards.
class AvtCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    tmp_ = fs::temp_directory_path() /
           ("avt_cli_test_" + std::to_string(getpid()) + "_" + info->name());
    fs::remove_all(tmp_);
    fs::create_directories(tmp_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(tmp_);  // kept on failure for inspection
  }

  Result avt(const std::vector<std::string>& args, const AvtProcess::Options& options = {}) {
    const fs::path capture = tmp_ / ("call" + std::to_string(calls_++));
    AvtProcess process(args, capture, options);
    const int code = process.wait();
    return {code, process.out(), process.err()};
  }

  // Bad input: exit code 2 and one message on stderr naming every part given.
  void expect_bad_input(const std::vector<std::string>& args, const std::vector<std::string>& named,
                        const AvtProcess::Options& options = {}) {
    const Result r = avt(args, options);
    std::string call = "avt";
    for (const std::string& a : args) call += " " + a;
    EXPECT_EQ(r.code, 2) << call << "\nstderr: " << r.err;
    for (const std::string& part : named)
      EXPECT_NE(r.err.find(part), std::string::npos) << call << ": stderr should name \"" << part
                                                    << "\"\nstderr: " << r.err;
    EXPECT_EQ(r.err.find("runtime error"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << r.err;
  }

  fs::path tmp_;
  int calls_ = 0;
};

// ---------------------------------------------------------------------------------------------
// avt run: outputs
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, RunWritesVideoTrajectoryAndSummary) {
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", "tests/testdata/box_scene.json", "--agent", "idle", "--steps", "25", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;

  // Video: H.264 with one frame per step plus the reset frame.
  const VideoProbe video = probe_video(out / "video.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, 26);

  // Trajectory: header + reset row + one row per step, steps numbered 0..25 at 0.1 s.
  const Csv csv = read_csv(out / "trajectory.csv");
  EXPECT_EQ(read_lines(out / "trajectory.csv").size(), 27u);
  ASSERT_EQ(csv.rows.size(), 26u);
  for (const char* column : {"step", "time_s", "chaser_x_m", "chaser_y_m", "chaser_z_m", "target_x_m",
                             "p_C_T_z_m", "action", "reward", "in_view", "error_m", "collision", "lost_steps"})
    EXPECT_NE(std::find(csv.header.begin(), csv.header.end(), column), csv.header.end()) << column;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    EXPECT_EQ(csv.rows[i].at("step"), std::to_string(i));
    EXPECT_NEAR(csv.number(i, "time_s"), 0.1 * static_cast<double>(i), 1e-9);
    EXPECT_EQ(csv.rows[i].size(), csv.header.size()) << "row " << i;
  }
  EXPECT_EQ(csv.rows[0].at("action"), "-1");  // the reset row has no action
  EXPECT_EQ(csv.rows[1].at("action"), "0");   // idle
  EXPECT_NEAR(csv.number(0, "p_C_T_z_m"), 5.0, 1e-6);  // box_scene starts the target at r*

  // Summary: every documented key, consistent with the other two files.
  const nlohmann::json summary = read_json(out / "summary.json");
  for (const char* key : {"scene", "agent", "seed", "steps", "return", "terminated", "truncated", "interrupted",
                          "env_steps_per_s", "video_frames", "delta_v_mps", "propellant_kg"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["steps"], 25);
  EXPECT_EQ(summary["delta_v_mps"], 0.0);  // idle spends nothing
  EXPECT_EQ(summary["propellant_kg"], 0.0);
  EXPECT_EQ(summary["video_frames"], 26);
  EXPECT_EQ(summary["agent"], "idle");
  EXPECT_EQ(summary["seed"], 3);  // the scene's seed
  EXPECT_EQ(summary["interrupted"], false);
  EXPECT_EQ(summary["terminated"], false);
  EXPECT_GT(summary["env_steps_per_s"].get<double>(), 0.0);
  double reward_sum = 0;
  for (std::size_t i = 1; i < csv.rows.size(); ++i) reward_sum += csv.number(i, "reward");
  EXPECT_NEAR(summary["return"].get<double>(), reward_sum, 1e-4);

  EXPECT_TRUE(partial_files(out).empty()) << partial_files(out).front();
}

// actions.csv, actions.png and summary.json's "actions" hold the decisions per phase, and the
// phases agree with the trajectory: a decision is counted in the phase of the row before it
// (lost: out of view; tracking: in view once within 1 m of r*; approach: in view before that).
TEST_F(AvtCli, RunWritesActionStatisticsPerPhaseThatMatchTheTrajectory) {
  const fs::path out = tmp_ / "run";
  // Constant forward thrust at a box 3 m beyond r*: it approaches, passes r*, then loses it.
  const Result r = avt({"run", kData + "forward_box.json", "--agent", "script:" + kData + "script_forward.json",
                        "--steps", "200", "--no-video", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv trajectory = read_csv(out / "trajectory.csv");
  std::map<std::string, long> expected;  // phase -> decisions, all of them action 5
  bool reached = false;
  for (std::size_t i = 1; i < trajectory.rows.size(); ++i) {
    const bool in_view = trajectory.rows[i - 1].at("in_view") == "1";
    if (in_view && trajectory.number(i - 1, "error_m") <= 1.0) reached = true;
    ++expected[!in_view ? "lost" : (reached ? "tracking" : "approach")];
    ASSERT_EQ(trajectory.rows[i].at("action"), "5");
  }
  EXPECT_GT(expected["approach"], 0);
  EXPECT_GT(expected["tracking"], 0);

  const Csv actions = read_csv(out / "actions.csv");
  ASSERT_EQ(actions.rows.size(), 11u);
  for (int a = 0; a < 11; ++a) {
    const auto& row = actions.rows[a];
    EXPECT_EQ(row.at("action"), std::to_string(a));
    for (const std::string phase : {"approach", "tracking", "lost"}) {
      EXPECT_EQ(std::stol(row.at(phase + "_count")), a == 5 ? expected[phase] : 0) << phase << " action " << a;
      EXPECT_DOUBLE_EQ(std::stod(row.at(phase + "_share")), a == 5 && expected[phase] > 0 ? 1.0 : 0.0);
    }
    EXPECT_EQ(std::stol(row.at("all_count")), a == 5 ? 200 : 0);
  }
  EXPECT_GT(cv::imread((out / "actions.png").string()).cols, 0);
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["actions"]["steps"], 200);
  EXPECT_EQ(summary["actions"]["most_chosen"], 5);
  EXPECT_EQ(summary["actions"]["phases"]["approach"]["steps"], expected["approach"]);
  EXPECT_EQ(summary["actions"]["phases"]["tracking"]["steps"], expected["tracking"]);
  EXPECT_EQ(summary["actions"]["phases"]["lost"]["steps"], expected["lost"]);
  // 50 N for 200 steps of 0.1 s on 113.9 kg: F t / m, and its propellant at the default 220 s.
  const double delta_v = 50.0 * 20.0 / 113.9;
  EXPECT_NEAR(summary["delta_v_mps"].get<double>(), delta_v, 1e-9);
  EXPECT_NEAR(summary["propellant_kg"].get<double>(), 113.9 * (1 - std::exp(-delta_v / (220.0 * 9.80665))), 1e-9);
  EXPECT_NE(r.out.find("delta-v 8.780 m/s"), std::string::npos) << r.out;
}

TEST_F(AvtCli, NoVideoSkipsTheVideoFile) {
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", "tests/testdata/box_scene.json", "--agent", "idle", "--steps", "5", "--no-video",
                        "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(out / "video.mp4"));
  EXPECT_EQ(read_json(out / "summary.json")["video_frames"], 0);
  EXPECT_EQ(read_lines(out / "trajectory.csv").size(), 7u);
  EXPECT_TRUE(partial_files(out).empty());
}

TEST_F(AvtCli, StepsBeyondMaxStepsTruncateAtTheScenesLimit) {
  // box_scene.json has max_steps 30.
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", "tests/testdata/box_scene.json", "--agent", "idle", "--steps", "500", "--no-video",
                        "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["steps"], 30);
  EXPECT_EQ(summary["truncated"], true);
  EXPECT_EQ(summary["terminated"], false);
  EXPECT_EQ(read_lines(out / "trajectory.csv").size(), 32u);
}

TEST_F(AvtCli, SeedFlagOverridesTheScenesSeed) {
  const fs::path out = tmp_ / "run";
  ASSERT_EQ(avt({"run", "tests/testdata/box_scene.json", "--agent", "random", "--seed", "12345", "--steps", "3",
                 "--no-video", "--out", out.string()})
                .code,
            0);
  EXPECT_EQ(read_json(out / "summary.json")["seed"], 12345);
  EXPECT_EQ(read_json(out / "summary.json")["agent"], "random");
}

TEST_F(AvtCli, RelativeMeshPathResolvesAgainstTheSceneFolder) {
  // Run from the temp dir with an absolute scene path: "../box.obj" must resolve next to the scene.
  AvtProcess::Options options;
  options.working_dir = tmp_;
  const Result r = avt({"run", (kSourceDir / kData / "forward_box.json").string(), "--agent", "idle", "--steps", "3",
                        "--no-video", "--out", "relative_out"},
                       options);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp_ / "relative_out" / "trajectory.csv"));  // --out is relative to the working dir
}

// ---------------------------------------------------------------------------------------------
// avt run: interruption
// ---------------------------------------------------------------------------------------------

// Starts a long run, waits until it has logged a few steps, then sends `signal_number`.
void check_signal_leaves_playable_outputs(const fs::path& tmp, int signal_number) {
  const fs::path out = tmp / "run";
  {
    AvtProcess process({"run", kData + "long_box.json", "--agent", "idle", "--steps", "100000", "--out", out.string()},
                       tmp / "capture", {});
    // Wait (at least 1.5 s, at most 15 s) until the partial trajectory holds > 10 rows.
    const auto start = std::chrono::steady_clock::now();
    while (true) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::size_t rows = read_lines(out / "trajectory.part.csv").size();
      if ((elapsed > 1.5 && rows > 10) || elapsed > 15) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    // While running, outputs carry their temporary names.
    EXPECT_TRUE(fs::exists(out / "trajectory.part.csv"));
    EXPECT_TRUE(fs::exists(out / "video.part.mp4"));
    EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
    EXPECT_FALSE(fs::exists(out / "summary.json"));
    process.signal(signal_number);
    EXPECT_EQ(process.wait(20), 130) << process.err();
  }
  const std::vector<std::string> lines = read_lines(out / "trajectory.csv");
  const int rows = static_cast<int>(lines.size()) - 1;  // without the header
  EXPECT_GT(rows, 5);
  const VideoProbe video = probe_video(out / "video.mp4");
  EXPECT_EQ(video.codec, "h264");
  EXPECT_EQ(video.frames, rows);
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const nlohmann::json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["interrupted"], true);
  EXPECT_EQ(summary["steps"], rows - 1);
  EXPECT_EQ(summary["video_frames"], rows);
  // The last row is complete: as many cells as the header.
  EXPECT_EQ(split(lines.back(), ',').size(), split(lines.front(), ',').size());
  EXPECT_TRUE(partial_files(out).empty());
}

TEST_F(AvtCli, SigintLeavesPlayableVideoAndSavedRows) { check_signal_leaves_playable_outputs(tmp_, SIGINT); }

TEST_F(AvtCli, SigtermLeavesPlayableVideoAndSavedRows) { check_signal_leaves_playable_outputs(tmp_, SIGTERM); }

// ---------------------------------------------------------------------------------------------
// avt run: determinism
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, SameSeedGivesIdenticalTrajectory) {
  // random_box.json draws the initial state, the tumble and the actuator noise from the seed.
  const auto run = [&](const std::string& seed, const std::string& name) {
    const fs::path out = tmp_ / name;
    const Result r = avt({"run", kData + "random_box.json", "--agent", "random", "--seed", seed, "--steps", "40",
                          "--no-video", "--out", out.string()});
    EXPECT_EQ(r.code, 0) << r.err;
    return out / "trajectory.csv";
  };
  const fs::path a = run("9", "a"), b = run("9", "b"), c = run("10", "c");
  const std::string text_a = read_text(a);
  ASSERT_FALSE(text_a.empty());
  EXPECT_EQ(text_a, read_text(b));
  EXPECT_NE(text_a, read_text(c));
  // A different seed also changes the environment's draw, not only the agent's.
  EXPECT_NE(read_csv(a).rows.at(0).at("target_x_m"), read_csv(c).rows.at(0).at("target_x_m"));
}

// ---------------------------------------------------------------------------------------------
// avt run: script agent
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, ScriptForwardInForceModeAcceleratesAtForceOverMass) {
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", kData + "forward_box.json", "--agent", "script:" + kData + "script_forward.json",
                        "--steps", "30", "--no-video", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv csv = read_csv(out / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 31u);
  const double a = 50.0 / 113.9;  // m/s^2, max_force_n / mass_kg
  for (std::size_t i = 1; i < csv.rows.size(); ++i) EXPECT_EQ(csv.rows[i].at("action"), "5") << "row " << i;
  for (std::size_t i : {10u, 20u, 30u}) {
    const double t = 0.1 * static_cast<double>(csv.number(i, "step"));
    const double expected = 0.5 * a * t * t;
    EXPECT_GT(csv.number(i, "chaser_z_m"), 0.0);
    EXPECT_NEAR(csv.number(i, "chaser_z_m"), expected, 0.02 * expected) << "step " << i;
    EXPECT_NEAR(csv.number(i, "chaser_vz_mps"), a * t, 0.02 * a * t) << "step " << i;
    EXPECT_NEAR(csv.number(i, "chaser_x_m"), 0.0, 1e-6);
    EXPECT_NEAR(csv.number(i, "chaser_y_m"), 0.0, 1e-6);
    // The target holds still in I, so it comes closer in C by the same distance.
    EXPECT_NEAR(csv.number(i, "p_C_T_z_m"), 8.0 - csv.number(i, "chaser_z_m"), 1e-4);
  }
  EXPECT_EQ(csv.rows.back().at("collision"), "0");
}

TEST_F(AvtCli, ScriptEntriesApplyFromTheirStepInVelocityMode) {
  // Entries are given out of order: action 1 (+x) from step 0, action 0 from step 5.
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", kData + "velocity_box.json", "--agent",
                        "script:" + kData + "script_right_then_stop.json", "--steps", "10", "--no-video", "--out",
                        out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv csv = read_csv(out / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 11u);
  for (std::size_t i = 1; i <= 10; ++i)
    EXPECT_EQ(csv.rows[i].at("action"), i <= 5 ? "1" : "0") << "row " << i;  // row i holds the command of step i-1
  // 2 m/s for 5 periods of 0.1 s, then still.
  EXPECT_NEAR(csv.number(5, "chaser_x_m"), 1.0, 0.01);
  EXPECT_NEAR(csv.number(10, "chaser_x_m"), 1.0, 0.01);
  EXPECT_NEAR(csv.number(10, "chaser_vx_mps"), 0.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Bad input: exit code 2, one message naming the file and the field
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, UnknownSceneKeyExitsTwoNamingFileAndKey) {
  expect_bad_input({"run", kData + "bad_unknown_key.json", "--out", (tmp_ / "o").string()},
                   {"bad_unknown_key.json", "$.camera.fov_degrees", "unknown key"});
}

TEST_F(AvtCli, AnUnknownPerturbationExitsTwoBeforeAnyMeasurement) {
  expect_bad_input({"bench", "--perturb", "camera_noise,lens_flare"},
                   {"--perturb", "lens_flare", "camera_noise, depth_model"});
  expect_bad_input({"eval", "--agent", "random", "--perturb", "depth", "--out", (tmp_ / "o").string()},
                   {"--perturb", "\"depth\""});
}

TEST_F(AvtCli, OutOfRangeValueExitsTwoNamingFieldAndRange) {
  expect_bad_input({"run", kData + "bad_fov_range.json", "--out", (tmp_ / "o").string()},
                   {"bad_fov_range.json", "$.camera.fov_x_deg", "500", "170"});
}

TEST_F(AvtCli, MalformedSceneJsonExitsTwoNamingFile) {
  expect_bad_input({"run", kData + "bad_malformed.json", "--out", (tmp_ / "o").string()},
                   {"bad_malformed.json", "malformed JSON", "line 3"});
}

// Found by tests/fuzz/scene_json_fuzzer: a number too large for a double made the JSON
// parser throw out_of_range, which escaped as a runtime error (exit 1) instead of bad input.
TEST_F(AvtCli, ANumberTooLargeForADoubleIsMalformedJsonExitTwo) {
  expect_bad_input({"scene", "validate", kData + "bad_number_overflow.json"},
                   {"bad_number_overflow.json", "malformed JSON", "number overflow"});
}

TEST_F(AvtCli, MissingMeshExitsTwoNamingMeshAndField) {
  expect_bad_input({"run", kData + "bad_missing_mesh.json", "--out", (tmp_ / "o").string()},
                   {"no_such_mesh.obj", "$.targets[0].mesh_path", "not found"});
}

TEST_F(AvtCli, CorruptStlMeshExitsTwoNamingMeshAndField) {
  expect_bad_input({"run", kData + "bad_corrupt_stl.json", "--out", (tmp_ / "o").string()},
                   {"corrupt.stl", "$.targets[0].mesh_path"});
}

TEST_F(AvtCli, CorruptObjMeshExitsTwoNamingMeshAndField) {
  expect_bad_input({"run", kData + "bad_corrupt_obj.json", "--out", (tmp_ / "o").string()},
                   {"corrupt.obj", "$.targets[0].mesh_path"});
}

// A private one-model library (tests/testdata/cli/assets) keeps this independent of assets/targets.
AvtProcess::Options test_library() {
  AvtProcess::Options options;
  options.env.emplace_back("AVT_ASSET_DIR", (kSourceDir / kData / "assets").string());
  return options;
}

TEST_F(AvtCli, UnknownLibraryModelExitsTwoNamingSceneFieldAndLibrary) {
  expect_bad_input({"run", kData + "bad_unknown_model.json", "--out", (tmp_ / "o").string()},
                   {"bad_unknown_model.json", "$.targets[0].model", "asteroid_99", "test_box"}, test_library());
}

TEST_F(AvtCli, LibraryModelLoadsFromTheManifest) {
  const Result r = avt({"run", kData + "library_box.json", "--agent", "idle", "--no-video", "--out",
                        (tmp_ / "o").string()},
                       test_library());
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_json(tmp_ / "o" / "summary.json")["steps"], 10);
}

TEST_F(AvtCli, CrossFieldRulesExitTwoNamingTheField) {
  expect_bad_input({"scene", "validate", kData + "bad_depth_order.json"},
                   {"bad_depth_order.json", "$.targets[0].initial.depth_max_m", "depth_min_m"});
  expect_bad_input({"scene", "validate", kData + "bad_far_before_near.json"},
                   {"bad_far_before_near.json", "$.camera.far_m", "near_m"});
  expect_bad_input({"scene", "validate", kData + "bad_model_and_mesh.json"},
                   {"bad_model_and_mesh.json", "$.targets[0].model", "exactly one"});
  expect_bad_input({"scene", "validate", kData + "bad_no_targets.json"},
                   {"bad_no_targets.json", "$.targets", "at least one target"});
  expect_bad_input({"scene", "validate", kData + "bad_patience.json"},
                   {"bad_patience.json", "$.episode.patience_steps", "20"});
}

TEST_F(AvtCli, UnknownAgentExitsTwoNamingTheFlag) {
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", "dqn_9000", "--out", (tmp_ / "o").string()},
                   {"--agent", "dqn_9000", "idle, random, script:FILE"});
}

// A model trained in position mode meets a force scene: refused, naming both sides, unless
// --allow-mismatch, which runs it and records the difference.
TEST_F(AvtCli, AModelForAnotherActuatorExitsTwoNamingSceneAndModel) {
  const std::string model = "dqn:assets/models/convnet_rgbd.avtdqn";
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", model, "--out", (tmp_ / "o").string()},
                   {"box_scene.json", "chaser.actuator", "\"force\"", "convnet_rgbd.avtdqn needs \"position\"",
                    "--allow-mismatch"});
  const fs::path out = tmp_ / "allowed";
  const Result r = avt({"run", "tests/testdata/box_scene.json", "--agent", model, "--allow-mismatch", "--steps", "3",
                        "--no-video", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --allow-mismatch"), std::string::npos) << r.err;
  const nlohmann::json summary = read_json(out / "summary.json");
  ASSERT_TRUE(summary.contains("allowed_mismatches")) << summary.dump();
  EXPECT_NE(summary["allowed_mismatches"][0].get<std::string>().find("chaser.actuator"), std::string::npos);
  EXPECT_EQ(summary["steps"], 3);
}

TEST_F(AvtCli, MalformedScriptExitsTwoNamingTheScript) {
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", "script:" + kData + "script_malformed.json",
                    "--out", (tmp_ / "o").string()},
                   {"script_malformed.json", "malformed JSON"});
}

TEST_F(AvtCli, BadScriptEntriesExitTwoNamingScriptAndField) {
  const std::string out = (tmp_ / "o").string();
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", "script:" + kData + "script_bad_action.json",
                    "--out", out},
                   {"script_bad_action.json", "$.actions[0].action", "10"});
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent",
                    "script:" + kData + "script_unknown_key.json", "--out", out},
                   {"script_unknown_key.json", "$.actions[0].duration", "unknown key"});
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", "script:" + kData + "script_empty.json",
                    "--out", out},
                   {"script_empty.json", "$.actions", "at least one"});
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--agent", "script:" + kData + "no_such_script.json",
                    "--out", out},
                   {"no_such_script.json", "cannot open"});
}

TEST_F(AvtCli, BadFlagExitsTwoNamingTheFlag) {
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--bogus"}, {"--bogus"});
  expect_bad_input({"run", "--bogus"}, {});
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--steps", "-3"}, {"--steps"});
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--seed", "abc"}, {"--seed"});
  expect_bad_input({"bench", "--steps", "0"}, {"--steps"});
  expect_bad_input({}, {"subcommand"});
}

TEST_F(AvtCli, MissingSceneFileExitsTwoNamingTheFile) {
  expect_bad_input({"run", kData + "no_such_scene.json", "--out", (tmp_ / "o").string()},
                   {"no_such_scene.json", "cannot open"});
  expect_bad_input({"run"}, {"scene"});  // the positional is required
}

TEST_F(AvtCli, BadInputWritesNoOutputFiles) {
  const fs::path out = tmp_ / "o";
  expect_bad_input({"run", kData + "bad_fov_range.json", "--out", out.string()}, {"bad_fov_range.json"});
  EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

// Known bugs, disabled until fixed (see the test names):
// `--seed -3` is accepted and wraps to 18446744073709551613 (CLI11 converts to uint64).
TEST_F(AvtCli, NegativeSeedExitsTwoNamingTheFlag) {
  expect_bad_input({"run", "tests/testdata/box_scene.json", "--seed", "-3", "--steps", "1", "--no-video", "--out",
                    (tmp_ / "o").string()},
                   {"--seed"});
}

// A folder given as the scene exits 1 with "basic_filebuf::underflow error reading the file".
TEST_F(AvtCli, SceneThatIsAFolderExitsTwoNamingIt) {
  expect_bad_input({"scene", "validate", kData + "assets"}, {"assets"});
}

// ---------------------------------------------------------------------------------------------
// avt scene validate
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, SceneValidateAcceptsAGoodScene) {
  for (const std::string& scene : {std::string("tests/testdata/box_scene.json"), kData + "random_box.json",
                                   kData + "forward_box.json", kData + "velocity_box.json", kData + "long_box.json"}) {
    const Result r = avt({"scene", "validate", scene});
    EXPECT_EQ(r.code, 0) << scene << "\n" << r.err;
    EXPECT_NE(r.out.find("ok"), std::string::npos) << r.out;
  }
}

TEST_F(AvtCli, SceneValidateRejectsABadScene) {
  expect_bad_input({"scene", "validate", kData + "bad_fov_range.json"}, {"bad_fov_range.json", "$.camera.fov_x_deg"});
  // Validation compiles the world, so it also loads the meshes.
  expect_bad_input({"scene", "validate", kData + "bad_missing_mesh.json"},
                   {"no_such_mesh.obj", "$.targets[0].mesh_path"});
  expect_bad_input({"scene", "validate", kData + "bad_corrupt_stl.json"}, {"corrupt.stl"});
}

// Malformed user meshes are imported in a child process (engine/io/isolated_mesh_import.h):
// one that crashes the importer, one that makes it loop, one that makes it allocate without end.
// Each exits 2 naming the file and the reason, within seconds, from validate and run alike.
TEST_F(AvtCli, MalformedMeshesExitTwoInSecondsFromValidateAndRun) {
  const std::string dir = "tests/testdata/malformed/";
  // Bounds small enough that the test costs little; the defaults are tested in the engine.
  const AvtProcess::Options bounded{{{"AVT_MESH_MEMORY_MB", "512"}, {"AVT_MESH_TIME_S", "3"}}, std::nullopt};
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"body_cut_after_header", "the importer crashed"},
      {"header_cut_mid_property_list", "the importer took over 3 s"},
      {"absurd_vertex_count", "the importer"}};
  for (const auto& [name, reason] : cases) {
    const std::string scene = dir + name + ".json";
    expect_bad_input({"scene", "validate", scene}, {name + ".json", "$.targets[0].mesh_path", name + ".", reason}, bounded);
    expect_bad_input({"run", scene, "--steps", "5", "--out", (tmp_ / name).string()}, {name + ".", reason}, bounded);
  }
}

// Textures as Windows exporters write them (tests/testdata/cli/textures): a backslash and
// another case resolve; a missing texture is a warning; one that cannot be decoded, exit 2.
TEST_F(AvtCli, TexturesResolveAsExportedAndAMissingOneIsAWarning) {
  const std::string dir = kData + "textures/";
  const Result windows = avt({"scene", "validate", dir + "box_windows.json"});
  EXPECT_EQ(windows.code, 0) << windows.err;
  EXPECT_EQ(windows.err.find("warning"), std::string::npos) << windows.err;
  const Result missing = avt({"scene", "validate", dir + "box_missing_texture.json"});
  EXPECT_EQ(missing.code, 0) << missing.err;
  EXPECT_NE(missing.err.find("warning: "), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("gone.jpg"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("flat"), std::string::npos) << missing.err;
  expect_bad_input({"scene", "validate", dir + "box_broken_texture.json"}, {"box_broken_texture.obj", "broken.png"});
}

TEST_F(AvtCli, ABadMeshImportLimitExitsTwoNamingTheVariable) {
  expect_bad_input({"scene", "validate", "tests/testdata/box_scene.json"}, {"AVT_MESH_TIME_S", "positive"},
                   {{{"AVT_MESH_TIME_S", "soon"}}, std::nullopt});
}

// ---------------------------------------------------------------------------------------------
// Disks that fail
// ---------------------------------------------------------------------------------------------

// `avt ARGS` with its output folder on a tmpfs of its own, mounted with `mount_options`, in a
// private user and mount namespace (unshare), so the test needs no root and leaves no mount.
// The folder's contents are copied out to `copy` before the namespace goes.
struct FailingDiskRun {
  int code = -1;
  std::string err;
  std::vector<std::string> files;  // names under the output folder, as the run left them
};

FailingDiskRun run_on_tmpfs(const fs::path& tmp, const std::string& mount_options, const std::string& args) {
  const fs::path mount = tmp / "disk", copy = tmp / "copy", err = tmp / "stderr.txt", code = tmp / "code.txt";
  fs::create_directories(mount);
  fs::create_directories(copy);
  const std::string script = "mount -t tmpfs -o " + mount_options + " tmpfs " + mount.string() + " || exit 99; " +
                             kAvt + " " + args + " --out " + (mount / "run").string() + " 2>" + err.string() +
                             " >/dev/null; echo \\$? >" + code.string() + "; cp -a " + mount.string() + "/. " +
                             copy.string() + "/ 2>/dev/null; true";
  const std::string command = "cd '" + kSourceDir.string() + "' && unshare -rm sh -c \"" + script + "\"";
  FailingDiskRun run;
  if (std::system(command.c_str()) != 0 || !fs::exists(code)) return run;
  run.code = std::stoi(read_text(code));
  run.err = read_text(err);
  if (fs::exists(copy / "run"))
    for (const auto& entry : fs::directory_iterator(copy / "run")) run.files.push_back(entry.path().filename().string());
  return run;
}

// Lines of stderr that report an error (progress lines go there too).
int error_lines(const std::string& err) {
  int n = 0;
  std::istringstream lines(err);
  for (std::string line; std::getline(lines, line);) n += line.find("error") != std::string::npos;
  return n;
}

bool unshare_works() { return std::system("unshare -rm true >/dev/null 2>&1") == 0; }

TEST_F(AvtCli, AFullDiskExitsOneWithOneMessageAndRenamesNoPartialFile) {
  if (!unshare_works()) GTEST_SKIP() << "unshare -rm is not permitted here (user namespaces are off)";
  // 160 kB: the video of a 400-step run needs several times that.
  const FailingDiskRun run = run_on_tmpfs(tmp_, "size=160k", "run " + kData + "long_box.json --agent idle --steps 400");
  ASSERT_NE(run.code, -1) << "the tmpfs could not be mounted";
  EXPECT_EQ(run.code, 1) << run.err;
  EXPECT_NE(run.err.find("No space left on device"), std::string::npos) << run.err;
  EXPECT_EQ(error_lines(run.err), 1) << "one message:\n" << run.err;
  // Whatever was cut short stays .part: no output took its final name.
  for (const std::string& name : run.files) EXPECT_NE(name.find(".part"), std::string::npos) << name;
}

TEST_F(AvtCli, AReadOnlyOutputFolderExitsOneNamingIt) {
  if (!unshare_works()) GTEST_SKIP() << "unshare -rm is not permitted here (user namespaces are off)";
  for (const std::string& command : {std::string("run ") + kData + "forward_box.json --agent idle --steps 3",
                                     std::string("eval --agent idle --split eval --repeats 1 --max-steps 3")}) {
    const FailingDiskRun run = run_on_tmpfs(tmp_, "ro", command);
    ASSERT_NE(run.code, -1) << "the tmpfs could not be mounted";
    EXPECT_EQ(run.code, 1) << command << "\n" << run.err;
    EXPECT_NE(run.err.find("cannot write to output folder"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("Read-only file system"), std::string::npos) << run.err;
    EXPECT_EQ(error_lines(run.err), 1) << "one message:\n" << run.err;
  }
}

// ---------------------------------------------------------------------------------------------
// docs/scene-format.md
// ---------------------------------------------------------------------------------------------

// The first ```json block after `marker` in the document.
std::string json_block_after(const std::string& document, const std::string& marker) {
  const std::size_t at = document.find(marker);
  if (at == std::string::npos) return "";
  const std::size_t open = document.find("```json\n", at);
  if (open == std::string::npos) return "";
  const std::size_t begin = open + 8;
  const std::size_t close = document.find("```", begin);
  return close == std::string::npos ? "" : document.substr(begin, close - begin);
}

// Every key path of a JSON value ("$.targets[1].initial.p_C_T_m"), arrays of numbers as leaves.
void collect_keys(const nlohmann::json& value, const std::string& path, std::set<std::string>& keys) {
  if (value.is_object()) {
    for (const auto& [key, child] : value.items()) {
      keys.insert(path + "." + key);
      collect_keys(child, path + "." + key, keys);
    }
  } else if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) collect_keys(value[i], path + "[" + std::to_string(i) + "]", keys);
  }
}

TEST_F(AvtCli, DocsCompleteExampleHoldsEveryKeyAndValidates) {
  const std::string doc = read_text(kSourceDir / "docs/scene-format.md");
  const std::string text = json_block_after(doc, "<!-- example-scene");
  ASSERT_FALSE(text.empty()) << "no example-scene block in docs/scene-format.md";
  nlohmann::json example = nlohmann::json::parse(text);

  // Complete: the example has exactly the keys a saved scene has.
  const nlohmann::json saved = avt::scene_to_json(avt::scene_from_json(example, "docs/scene-format.md"));
  std::set<std::string> example_keys, saved_keys;
  collect_keys(example, "$", example_keys);
  collect_keys(saved, "$", saved_keys);
  EXPECT_EQ(example_keys, saved_keys);

  // Valid, models and meshes included, once pointed at the test library and the test box.
  ASSERT_EQ(example["targets"].size(), 2u);
  example["targets"][0]["model"] = "test_box";
  example["targets"][1]["mesh_path"] = (kSourceDir / "tests/testdata/box.obj").string();
  const fs::path scene = tmp_ / "example.json";
  std::ofstream(scene) << example.dump(2);
  const Result r = avt({"scene", "validate", scene.string()}, test_library());
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST_F(AvtCli, DocsActionScriptExampleRuns) {
  const std::string doc = read_text(kSourceDir / "docs/scene-format.md");
  const std::string text = json_block_after(doc, "## Action scripts");
  ASSERT_FALSE(text.empty()) << "no action-script block in docs/scene-format.md";
  const fs::path script = tmp_ / "script.json";
  std::ofstream(script) << text;
  const fs::path out = tmp_ / "run";
  const Result r = avt({"run", kData + "forward_box.json", "--agent", "script:" + script.string(), "--steps", "32",
                        "--no-video", "--out", out.string()});
  ASSERT_EQ(r.code, 0) << r.err;
  const Csv csv = read_csv(out / "trajectory.csv");
  ASSERT_EQ(csv.rows.size(), 33u);
  EXPECT_EQ(csv.rows[30].at("action"), "5");  // decided at step 29
  EXPECT_EQ(csv.rows[31].at("action"), "0");  // decided at step 30
}

// ---------------------------------------------------------------------------------------------
// Help
// ---------------------------------------------------------------------------------------------

TEST_F(AvtCli, HelpDocumentsEveryFlag) {
  const Result top = avt({"--help"});
  EXPECT_EQ(top.code, 0);
  for (const char* word : {"run", "bench", "scene"}) EXPECT_NE(top.out.find(word), std::string::npos) << word;

  const Result run = avt({"run", "--help"});
  EXPECT_EQ(run.code, 0);
  for (const char* flag : {"--agent", "--seed", "--steps", "--out", "--no-video", "idle", "random", "script:FILE"})
    EXPECT_NE(run.out.find(flag), std::string::npos) << flag << "\n" << run.out;

  const Result bench = avt({"bench", "--help"});
  EXPECT_EQ(bench.code, 0);
  for (const char* flag : {"--json", "--steps", "--warmup"})
    EXPECT_NE(bench.out.find(flag), std::string::npos) << flag << "\n" << bench.out;

  const Result validate = avt({"scene", "validate", "--help"});
  EXPECT_EQ(validate.code, 0);
  EXPECT_NE(validate.out.find("file"), std::string::npos) << validate.out;

  const Result docs = avt({"scene", "docs", "--help"});
  EXPECT_EQ(docs.code, 0);
  EXPECT_NE(docs.out.find("scene-format.md"), std::string::npos) << docs.out;
}

}  // namespace
