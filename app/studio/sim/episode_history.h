#pragma once
// The current episode step by step: the plot series and trajectory shown by the studio, and
// the rows of its trajectory CSV (written with app/common/trajectory_log.h on request).
#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "engine/env/observation.h"

namespace avt {

// Per-step series, oldest first (the reset row included).
struct EpisodeSeries {
  std::vector<float> reward;                 // reward of the step (0 on the reset row)
  std::vector<float> error_m;                // m, e = |p_C_T - r*|
  std::vector<float> distance_m;             // m, |p_C_T|
  std::vector<float> in_view;                // 1 in view, 0 not
  std::vector<float> delta_v_mps;            // m/s, the chaser's delta-v spent since reset
  std::vector<Eigen::Vector3f> chaser_I_m;   // m, chaser position in I
  std::vector<Eigen::Vector3f> target_I_m;   // m, tracked target position in I
};

class EpisodeHistory {
 public:
  void clear();
  // Records one step; action is the one that led to it (-1 for the reset row).
  void record(const StepResult& result, int action);
  // The last `max_samples` samples of every series.
  void copy_recent(EpisodeSeries& out, std::size_t max_samples) const;
  // Writes all rows since the reset (atomically: NAME.part.csv, then renamed).
  void write_csv(const std::filesystem::path& path) const;
  std::size_t rows() const { return rows_.size(); }

 private:
  // A step without its images: they belong to the environment's reused buffers.
  struct Row {
    StepResult result;
    int action = -1;
  };
  std::vector<Row> rows_;
  EpisodeSeries series_;
};

}  // namespace avt
