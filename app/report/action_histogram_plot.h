#pragma once
// The action histogram of app/common/action_statistics.h as a PNG: for each of the 11 actions,
// its share of the decisions in each episode phase (approach, tracking, lost), side by side.
// `avt run` (actions.png) and `avt eval` draw it with this one function.
#include <filesystem>
#include <string>

#include "app/common/action_statistics.h"

namespace avt {

void plot_action_histogram(const ActionStatistics& statistics, const std::string& title,
                           const std::filesystem::path& png);

}  // namespace avt
