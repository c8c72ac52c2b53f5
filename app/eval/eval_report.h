#pragma once
// summary.json and report.md of an evaluation: our AEL/AER beside the paper's, with the
// reward written out so the numbers can be read without the code.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/eval/evaluation.h"

namespace avt {

nlohmann::json eval_summary_json(const EvalResult& result);
void write_eval_summary(const EvalResult& result, const std::filesystem::path& path);
// Recomputes a summary's overall and per-target figures from its episodes (for summaries
// written before the speeds were weighted per decision).
void rescore_summary(nlohmann::json& summary, const std::vector<EpisodeRow>& rows);
void write_eval_report(const EvalResult& result, const std::filesystem::path& path);

// "| a | b |" rows shared with the experiment reports.
std::string markdown_number(double value, int decimals = 2);
std::string reward_description(const EpisodeSpec& episode);

}  // namespace avt
