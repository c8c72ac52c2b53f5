#include "app/cli/studio_launcher.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "engine/io/input_error.h"

namespace avt {

namespace fs = std::filesystem;

void add_studio_launcher(CLI::App& app) {
  app.add_subcommand("studio",
                     "Scene editor and teleoperation cockpit (a window; --offscreen renders a UI script without "
                     "display); runs avt-studio, see `avt studio --help`")
      ->allow_extras()
      ->prefix_command();
}

int launch_studio_if_asked(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "studio") != 0) return -1;
  // Beside this binary (the build's bin/ or the install's), else on PATH.
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  const fs::path beside = self.parent_path() / "avt-studio";
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  if (!error && fs::exists(beside)) {
    execv(beside.c_str(), args.data());
    std::fprintf(stderr, "runtime error: cannot start the studio %s: %s\n", beside.c_str(), std::strerror(errno));
    return kExitRuntimeFailure;
  }
  execvp("avt-studio", args.data());
  std::fprintf(stderr, "runtime error: the studio is a separate executable, avt-studio, found neither at %s nor on "
                       "PATH (build it with `cmake --build build --target avt-studio`)\n",
               beside.c_str());
  return kExitRuntimeFailure;
}

}  // namespace avt
