#pragma once
// `--merge` for one evaluation: folds the folders its shards wrote back into the layout of an
// unsharded run, after checking that every episode of the protocol is there exactly once.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/eval/evaluation.h"

namespace avt {

// Writes results.csv (protocol order), traces.csv, summary.json, report.md and the plots of
// `options` into options.out from `shard_folders` (shard 1..N of the same evaluation, each
// with a finished shard.json of `fingerprint`). summary.json gains "shards": each shard's
// episodes, wall time and speeds, the only figures that differ from an unsharded run.
// Throws InputError naming the shard file at fault. Returns the merged summary.
nlohmann::json merge_evaluation(const EvalOptions& options, const std::vector<std::filesystem::path>& shard_folders,
                                const std::string& fingerprint);

}  // namespace avt
