#pragma once
// `avt study qmap` (paper §V-B): what the Q-network has learnt, as heatmaps.
// 1. Recorded episodes: Q of every action at every step (actions x time), the chosen action
//    marked: qmap_episode_TARGET.csv / .png.
// 2. Spatial map: the target, still and at a fixed attitude, placed on a grid of offsets
//    around r* (x and y in +-2 m, z from 3 to 7 m in C); each action's Q and the greedy
//    action as heatmaps over x and y, one figure per depth: qmap_spatial_TARGET.csv,
//    qmap_spatial_TARGET_zZ.png. The grid is visited by stepping the chaser in position mode
//    (exact 0.5 m moves) around the still target, so one environment serves the whole grid;
//    the history is refilled at each point, so the network sees a still scene there.
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "agents/agent.h"
#include "app/study/spatial_qmap_request.h"
#include "app/study/study_progress.h"
#include "engine/env/action_set.h"
#include "engine/env/environment.h"

namespace avt {

// One decision of a recorded episode: the actions x time heatmap's column.
struct QDecision {
  int step = 0;                          // step of the observation the decision was made from
  int action = 0;                        // the action chosen (discrete_action_of the command)
  double error_m = 0;                    // m, e after the step it led to
  std::array<double, kActionCount> q{};  // the agent's Q of each action
};

// qmap_episode_TARGET.csv and .png: every decision with its Q-values, and the heatmap with the
// chosen action marked. `avt study qmap` and the studio's dump both write them here.
std::string qmap_episode_csv_name(const std::string& target);
std::string qmap_episode_png_name(const std::string& target);
void write_qmap_episode(const std::vector<QDecision>& decisions, const std::string& agent_name,
                        const std::string& target, const std::filesystem::path& out);

struct SpatialQmapCell {
  Eigen::Vector3d p_C_T_m = Eigen::Vector3d::Zero();  // m, where the target was set (and seen) in C
  int greedy = 0;                                     // argmax of q
  std::array<double, kActionCount> q{};               // the agent's Q of each action there
};

struct SpatialQmap {
  std::string target;       // library model (or mesh stem)
  std::string agent_name;
  SpatialQmapRequest request;
  int columns = 0;          // cells along x
  int rows = 0;             // cells along y (x-y) or z (x-z)
  std::vector<double> column_m;  // m, x of each column as set
  std::vector<double> row_m;     // m, y (x-y) or z (x-z) of each row as set
  std::vector<SpatialQmapCell> cells;  // row-major, x fastest
  double q_min = 0, q_max = 0;         // over all cells and actions
  const SpatialQmapCell& at(int column, int row) const { return cells[static_cast<std::size_t>(row * columns + column)]; }
};

// The scene a spatial map is swept in: target 0 alone, still, never lost, episodes unbounded.
SceneSpec spatial_qmap_scene(const SceneSpec& scene);
// Sets target 0 of `env` (built from spatial_qmap_scene) on every cell at attitude q_C_T and
// records the agent's Q there, its history refilled with that frame alone so it sees a still
// scene. Throws InputError when the agent reports no Q-values, StudyCancelled when asked to.
SpatialQmap compute_spatial_qmap(Environment& env, Agent& agent, const std::string& agent_spec,
                                 const SpatialQmapRequest& request, const Eigen::Quaterniond& q_C_T,
                                 std::uint64_t seed, const StudyProgress& progress = {});
// qmap_spatial_TARGET.csv: every map of one target, one row per cell.
std::string spatial_qmap_csv_name(const std::string& target);
void write_spatial_qmap_csv(const std::vector<SpatialQmap>& maps, const std::filesystem::path& csv);
// qmap_spatial_TARGET_zZ.png (x-y) or qmap_spatial_TARGET_yY.png (x-z): eleven Q panels and
// the greedy action on one figure.
std::string spatial_qmap_png_name(const SpatialQmap& map);
void plot_spatial_qmap(const SpatialQmap& map, const std::filesystem::path& png);

struct QmapStudyOptions {
  std::string agent;                                   // an agent reporting Q-values: dqn:PATH
  std::string targets = "eval";                        // eval | train | all | single:NAME | NAME,NAME
  std::string scene = "scenes/experiments/base.json";  // base scene: camera, episode rules
  std::string out = "out/study/qmap";                  // output folder
  int steps = 300;                                     // steps per recorded episode (one per target)
  double half_width_m = 2.0;                           // m, x and y offsets span +-half_width
  double grid_step_m = 0.5;                            // m, between grid cells (the target is set on each one)
  std::vector<double> depths_m = {3, 4, 5, 6, 7};      // m, z of the target in C for each map
  std::uint64_t seed = 0;                              // recorded episodes' seed
  bool quick = false;                                  // 1 target, 60 steps, 1 m grid, z 3/5/7
  bool allow_mismatch = false;                         // run an agent built for another scene (warned)
};

// Throws InputError on a bad agent (or one without Q-values), targets or grid.
void run_qmap_study(QmapStudyOptions options);

}  // namespace avt
