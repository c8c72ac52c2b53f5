// avt-studio: the studio's own executable, so that the headless `avt` links neither GLFW nor
// ImGui. `avt studio ARGS` runs it with the same arguments (app/cli/studio_launcher.h); run
// directly, `avt-studio ARGS` is the same as `avt studio ARGS`. Exit codes as for avt.
#include <CLI/CLI.hpp>
#include <cstring>
#include <vector>

#include "app/common/command_line.h"
#include "app/studio/studio_command.h"

int main(int argc, char** argv) {
  // The launcher passes "avt studio ..."; a direct start gets the "studio" word inserted.
  std::vector<char*> args(argv, argv + argc);
  if (args.size() < 2 || std::strcmp(args[1], "studio") != 0) args.insert(args.begin() + 1, const_cast<char*>("studio"));
  CLI::App app{"AVT Studio: active visual tracking of non-cooperative space objects", "avt"};
  app.require_subcommand(1);
  avt::StudioOptions studio;
  avt::add_studio_command(app, studio);
  return avt::run_command_line(app, static_cast<int>(args.size()), args.data(),
                               [&] { return avt::studio_command(studio); });
}
