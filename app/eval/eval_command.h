#pragma once
// `avt eval`: the evaluation protocol from the command line.
#include <CLI/CLI.hpp>

#include "app/eval/evaluation.h"

namespace avt {

void add_eval_command(CLI::App& app, EvalOptions& options);
int eval_command(const EvalOptions& options);

}  // namespace avt
