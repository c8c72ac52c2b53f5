#include "app/studio/studio_command.h"

#include <filesystem>

#include "agents/registry.h"
#include "app/studio/studio_app.h"
#include "engine/io/input_error.h"

namespace avt {

void add_studio_command(CLI::App& app, StudioOptions& o) {
  CLI::App* studio = app.add_subcommand(
      "studio", "Scene editor and teleoperation cockpit (a window; --offscreen renders a UI script without display)");
  studio->add_option("scene", o.scene, "Scene file to open (JSON, see docs/scene-format.md)")->capture_default_str();
  studio->add_option("--agent", o.agent, "Agent at start: " + agent_specs_help())->capture_default_str();
  studio->add_option("--seed", o.seed, "Episode seed (default: the scene's seed)")->check(CLI::NonNegativeNumber);
  studio->add_flag("--offscreen", o.offscreen, "Draw the UI into OSMesa with no display (needs --ui-script)");
  studio->add_option("--ui-script", o.ui_script, "UI script to replay (docs/studio.md)");
  studio->add_option("--out", o.out, "Folder for screenshots, videos and trajectories")->capture_default_str();
  studio->add_option("--status-file", o.status_file, "Write the studio's state as JSON here every frame");
  studio->add_option("--width", o.width_px, "Window width in px")->check(CLI::Range(320, 8192))->capture_default_str();
  studio->add_option("--height", o.height_px, "Window height in px")->check(CLI::Range(240, 8192))->capture_default_str();
  studio->add_option("--max-fps", o.max_fps, "UI frame-rate cap in a window")->check(CLI::Range(1.0, 1000.0))
      ->capture_default_str();
  studio->add_option("--frames", o.frames, "Quit after this many UI frames (0: never)")->check(CLI::NonNegativeNumber);
}

int studio_command(const StudioOptions& o) {
  if (o.offscreen && o.ui_script.empty())
    throw InputError("command line", "--offscreen", "needs --ui-script FILE (there is no one to click)");
  if (o.out.empty()) throw InputError("command line", "--out", "must name a folder");
  // The status file is rewritten every frame: its folder must exist from the start.
  if (!o.status_file.empty()) {
    const std::filesystem::path folder = std::filesystem::absolute(o.status_file).parent_path();
    if (!std::filesystem::is_directory(folder))
      throw InputError("command line", "--status-file", "folder " + folder.string() + " does not exist");
  }
  return run_studio(o);
}

}  // namespace avt
