#pragma once
// `avt eval`: the evaluation protocol from the command line, whole, one shard of it
// (--shard K/N into OUT/shards/K-of-N) or the merge of its shards (--merge).
#include <CLI/CLI.hpp>
#include <string>

#include "app/eval/evaluation.h"

namespace avt {

struct EvalCommandOptions {
  EvalOptions eval;    // the protocol
  std::string shard;   // "K/N": run only shard K of N ("" : all)
  bool merge = false;  // fold OUT/shards/*-of-N into OUT instead of running
};

void add_eval_command(CLI::App& app, EvalCommandOptions& options);
int eval_command(const EvalCommandOptions& options);

}  // namespace avt
