#pragma once
// What avt's and avt-studio's main share: parse the command line, then run the chosen
// command, with the exit codes of engine/io/input_error.h. Help exits 0; a parse error or an
// InputError prints one message and exits 2; any other failure prints one and exits 1.
#include <CLI/CLI.hpp>
#include <functional>

namespace avt {

int run_command_line(CLI::App& app, int argc, char** argv, const std::function<int()>& run_chosen);

}  // namespace avt
