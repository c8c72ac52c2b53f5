// avt-studio: the studio's own executable, so that the headless `avt` links neither GLFW nor
// ImGui. `avt studio ARGS` runs it with the same arguments (app/cli/studio_launcher.h); run
// directly, `avt-studio ARGS` is the same as `avt studio ARGS`. Exit codes as for avt.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "app/studio/studio_command.h"
#include "engine/io/input_error.h"

int main(int argc, char** argv) {
  // The launcher passes "avt studio ..."; a direct start has no "studio" word to drop.
  std::vector<char*> args(argv, argv + argc);
  if (args.size() < 2 || std::strcmp(args[1], "studio") != 0) args.insert(args.begin() + 1, const_cast<char*>("studio"));
  CLI::App app{"AVT Studio: active visual tracking of non-cooperative space objects", "avt"};
  app.require_subcommand(1);
  avt::StudioOptions studio;
  avt::add_studio_command(app, studio);
  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return avt::kExitBadInput;
  }
  try {
    return avt::studio_command(studio);
  } catch (const avt::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return avt::kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "runtime error: %s\n", e.what());
    return avt::kExitRuntimeFailure;
  }
}
