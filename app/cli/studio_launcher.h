#pragma once
// `avt studio ARGS` runs avt-studio, the studio's own executable beside avt, with the same
// arguments, in place of this process (exec): its window, signals and exit code are its own,
// and the headless avt links neither GLFW nor ImGui.
#include <CLI/CLI.hpp>

namespace avt {

// Lists `studio` in `avt --help`; its options are avt-studio's (`avt studio --help`).
void add_studio_launcher(CLI::App& app);

// When argv is `avt studio ...`, execs avt-studio and returns only if that failed: 1, after
// a message naming the path tried. Otherwise returns -1 and does nothing.
int launch_studio_if_asked(int argc, char** argv);

}  // namespace avt
