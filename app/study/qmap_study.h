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
#include <string>
#include <vector>

namespace avt {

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
