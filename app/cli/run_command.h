#pragma once
// `avt run SCENE`: one headless episode to video.mp4, trajectory.csv and summary.json.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace avt {

struct RunOptions {
  std::string scene;                  // scene file
  std::string agent = "random";       // agent spec
  std::optional<std::uint64_t> seed;  // episode seed (default: the scene's)
  int steps = 0;                      // steps cap (0: the scene's max_steps)
  std::string out = "out/run";        // output folder
  bool video = true;                  // write video.mp4
  bool allow_mismatch = false;        // run an agent built for another scene (logged)
};

void add_run_command(CLI::App& app, RunOptions& options);
int run_command(const RunOptions& options);

}  // namespace avt
