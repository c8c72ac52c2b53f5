#pragma once
// The Study panel's dump: what it shows, written into a folder by `avt study`'s and `avt run`'s
// own writers (no second implementation), so a dump and the CLI give the same files for the
// same inputs:
//   spatial Q map    qmap_spatial_TARGET.csv, qmap_spatial_TARGET_zZ.png (or _yY for x-z)
//   motion study     motion_actions.csv, motion_agreement.csv, summary.json,
//                    actions_by_pattern.png, agreement.png
//   Q over time      qmap_episode_TARGET.csv, qmap_episode_TARGET.png (this episode's decisions)
//   action stats     actions.csv, actions.png (the running agent since the studio started),
//                    actions_episode.csv (this episode, any agent)
#include <filesystem>
#include <string>
#include <vector>

#include "app/studio/sim/sim_snapshot.h"
#include "app/studio/study/study_results.h"

namespace avt {

// Returns the names of the files written. Throws std::runtime_error when the folder cannot be
// written (app/common's messages, naming the file).
// `running`: the scene the simulation runs (names the tracked target).
std::vector<std::string> dump_study(const StudyResults& results, const SimSnapshot& snapshot, const SceneSpec& running,
                                    const std::filesystem::path& folder);

}  // namespace avt
