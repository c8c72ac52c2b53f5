#pragma once
// trajectory.csv: one row per step with time, chaser and target states in I, p_C_T,
// the action, the reward and in_view. Rows are flushed as they are written.
#include <filesystem>

#include "engine/env/observation.h"
#include "engine/io/csv_writer.h"

namespace avt {

class TrajectoryLog {
 public:
  explicit TrajectoryLog(const std::filesystem::path& path);
  // action: the discrete action that led to this step (-1 for the reset row or continuous).
  void write(const StepResult& result, int action);
  void close() { csv_.close(); }

 private:
  CsvWriter csv_;
};

}  // namespace avt
