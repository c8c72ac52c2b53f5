#pragma once
// The experiment's combined report.md and summary.json: one table row per experiment row,
// beside the paper's figures (Fig. 16 rows as agreement per motion pattern).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "app/experiment/experiment_plan.h"

namespace avt {

// `summaries[i]` is row i's summary.json. `shards` (null when unsharded) lists what each
// shard of a merged run spent; it goes into summary.json.
void write_experiment_report(const ExperimentOptions& options, const Experiment& experiment,
                             const std::vector<nlohmann::json>& summaries, const std::filesystem::path& out,
                             const nlohmann::json& shards = nullptr);

}  // namespace avt
