#include "app/studio/study/study_dump.h"

#include "app/report/action_histogram_plot.h"
#include "app/train/training_scene.h"
#include "engine/io/atomic_file.h"

namespace avt {

std::vector<std::string> dump_study(const StudyResults& results, const SimSnapshot& snapshot, const SceneSpec& running,
                                    const std::filesystem::path& folder) {
  create_output_folder(folder);
  std::vector<std::string> written;
  if (!snapshot.q_history.empty() && !running.targets.empty()) {
    const std::string target = target_name(running.targets[0]);
    write_qmap_episode(snapshot.q_history, snapshot.agent_name, target, folder);
    written.insert(written.end(), {qmap_episode_csv_name(target), qmap_episode_png_name(target)});
  }
  if (results.qmap) {
    const SpatialQmap& map = *results.qmap;
    write_spatial_qmap_csv({map}, folder / spatial_qmap_csv_name(map.target));
    plot_spatial_qmap(map, folder / spatial_qmap_png_name(map));
    written.insert(written.end(), {spatial_qmap_csv_name(map.target), spatial_qmap_png_name(map)});
  }
  if (results.motion) {
    write_motion_study(*results.motion, results.motion_options, folder);
    written.insert(written.end(), {"motion_actions.csv", "motion_agreement.csv", "summary.json",
                                   "actions_by_pattern.png", "agreement.png"});
  }
  // The running agent's statistics since the studio started. Titled as `avt run` titles its
  // one episode while there has been only one, so the two give the same figure.
  const auto session = snapshot.session_actions.find(snapshot.agent_spec);
  if (session != snapshot.session_actions.end()) {
    session->second.write_csv(folder / "actions.csv");
    written.push_back("actions.csv");
    const std::string span = snapshot.episodes == 0 ? "seed " + std::to_string(snapshot.seed) : "since the studio started";
    if (session->second.steps() > 0) {
      plot_action_histogram(session->second, snapshot.scene_name + ": actions of " + snapshot.agent_spec + " (" + span + ")",
                            folder / "actions.png");
      written.push_back("actions.png");
    }
  }
  snapshot.episode_actions.write_csv(folder / "actions_episode.csv");
  written.push_back("actions_episode.csv");
  return written;
}

}  // namespace avt
