#pragma once
// The studio's UI state, apart from any drawing: the scene being edited and the one running,
// the selection, play state and speed, the agent choice, the observer camera, view options,
// recording state and the status message. Panels read it; only apply() changes it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/studio/model/edit_history.h"
#include "app/studio/model/orbit_camera.h"
#include "app/studio/model/ui_intent.h"
#include "app/studio/model/view_options.h"
#include "app/studio/sim/sim_command.h"
#include "app/studio/study/study_job.h"
#include "engine/scene/scene_spec.h"

namespace avt {

// What applying intents asks of the world outside the model.
struct UiEffects {
  std::vector<SimCommand> sim;                         // for the simulation thread, in order
  std::vector<std::filesystem::path> screenshots;      // PNGs of the window to write after this frame
  std::optional<std::filesystem::path> start_window_video;  // begin recording the window there
  bool stop_window_video = false;
  bool quit = false;
  std::optional<StudyJob> study_job;                   // for the Study panel's background worker
  bool cancel_study = false;
  std::optional<std::filesystem::path> study_dump;     // write the Study panel's results there
};

struct RecordingState {
  bool window = false;  // the whole window goes to an MP4
  bool camera = false;  // the chaser camera goes to an MP4 (written by the simulation)
  int window_videos = 0;   // videos started so far (numbers the files)
  int camera_videos = 0;
  int screenshots = 0;     // screenshots taken so far
  int trajectories = 0;    // trajectory CSVs exported so far
};

class UiModel {
 public:
  // `output_dir`: where screenshots, videos and exported trajectories go.
  UiModel(const SceneSpec& scene, std::string agent_spec, std::filesystem::path output_dir);

  void apply(const UiIntent& intent, UiEffects& effects);

  // The scene as edited; it reaches the simulation at the next reset, except an edit of the
  // sky alone (lighting, sensors), which the running episode takes at once (sim::ChangeSky).
  const SceneSpec& draft() const { return draft_; }
  // The scene the simulation was last told to run.
  const SceneSpec& running() const { return running_; }
  bool draft_pending() const { return draft_pending_; }
  // The draft differs from the scene as it is in its file (or, never saved, as it started).
  bool unsaved_edits() const;
  // The engine's message refusing the draft ("error: ..."), "" when it is acceptable.
  const std::string& draft_refusal() const { return draft_refusal_; }
  // Undo and redo of the draft's edits (model/edit_history.h).
  const EditHistory& history() const { return history_; }
  // The UI frame the next intents come from: edits of one field within a second merge.
  void set_frame(long frame) { frame_ = frame; }
  int selection() const { return selection_; }
  bool playing() const { return playing_; }
  double speed() const { return speed_; }
  bool as_fast_as_possible() const { return as_fast_as_possible_; }
  const std::string& agent_spec() const { return agent_spec_; }
  const OrbitCamera& orbit() const { return orbit_; }
  const ViewOptions& view() const { return view_; }
  const RecordingState& recording() const { return recording_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }
  // The latest message for the status bar, and whether it reports an error.
  const std::string& message() const { return message_; }
  bool message_is_error() const { return message_is_error_; }
  void set_message(std::string text, bool error);
  // The simulation refused the last scene sent (its message says why): the scene it still
  // runs is the one before, and the draft is pending again.
  void scene_refused();
  // Takes over what the simulation reports it is doing, once it has applied every command
  // sent: it may have paused itself (a failing agent) or kept its agent (a refused spec).
  void follow_simulation(bool playing, const std::string& agent_spec);

  // The path a numbered output file gets: output_dir/stem-NNN.extension.
  std::filesystem::path numbered_output(const std::string& stem, int number, const std::string& extension) const;

 private:
  void on(const ui::EditScene& i, UiEffects& e);
  void on(const ui::SelectTarget& i, UiEffects& e);
  void on(const ui::TogglePlay& i, UiEffects& e);
  void on(const ui::StepOnce& i, UiEffects& e);
  void on(const ui::ResetEpisode& i, UiEffects& e);
  void on(const ui::RevertScene& i, UiEffects& e);
  void on(const ui::SetSpeed& i, UiEffects& e);
  void on(const ui::SwitchAgent& i, UiEffects& e);
  void on(const ui::TeleopKey& i, UiEffects& e);
  void on(const ui::TeleopButton& i, UiEffects& e);
  void on(const ui::SetOrbit& i, UiEffects& e);
  void on(const ui::SetView& i, UiEffects& e);
  void on(const ui::ToggleHelp& i, UiEffects& e);
  void on(const ui::LoadScene& i, UiEffects& e);
  void on(const ui::SaveScene& i, UiEffects& e);
  void on(const ui::TakeScreenshot& i, UiEffects& e);
  void on(const ui::RecordWindow& i, UiEffects& e);
  void on(const ui::RecordCamera& i, UiEffects& e);
  void on(const ui::ExportTrajectory& i, UiEffects& e);
  void on(const ui::Quit& i, UiEffects& e);
  void on(const ui::ToggleStudy& i, UiEffects& e);
  void on(const ui::SweepQmap& i, UiEffects& e);
  void on(const ui::RunMotionStudy& i, UiEffects& e);
  void on(const ui::CancelStudy& i, UiEffects& e);
  void on(const ui::DumpStudy& i, UiEffects& e);
  void on(const ui::PlaceTarget& i, UiEffects& e);
  void on(const ui::Undo& i, UiEffects& e);
  void on(const ui::Redo& i, UiEffects& e);
  void on(const ui::JumpToEdit& i, UiEffects& e);
  void on(const ui::PushTarget& i, UiEffects& e);

  void set_draft(const SceneSpec& scene);
  // set_draft for an edit the history records (label: describe_edit's when empty).
  void edit_draft(const SceneSpec& scene, const std::string& label = "");
  // A valid draft that differs from the running scene only in its sky goes to the running
  // episode now (sim::ChangeSky) and is no longer pending.
  void apply_live(UiEffects& e);
  // The draft at a history entry, said in the status line.
  void show_history_step(const char* verb);

  SceneSpec draft_;
  EditHistory history_;          // every draft the editor made, for undo and redo
  long frame_ = 0;               // UI frame the intents being applied come from
  SceneSpec saved_;              // the scene as last loaded or saved: what its file holds
  SceneSpec running_;
  SceneSpec previous_running_;   // running_ before the last scene was sent
  bool draft_pending_ = false;
  std::string draft_refusal_;
  int selection_ = 0;            // index into draft_.targets
  bool playing_ = false;
  double speed_ = 1.0;           // unitless
  bool as_fast_as_possible_ = false;
  std::string agent_spec_;
  OrbitCamera orbit_;
  ViewOptions view_;
  RecordingState recording_;
  std::filesystem::path output_dir_;
  std::string message_;
  bool message_is_error_ = false;
};

}  // namespace avt
