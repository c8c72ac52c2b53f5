#pragma once
// What panels and keys ask for. Panels read the model and the latest snapshot and emit
// intents; UiModel::apply turns them into model changes and simulation commands. Panels never
// change the model or talk to the simulation themselves.
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "agents/manual/manual_agent.h"
#include "app/studio/model/orbit_camera.h"
#include "app/studio/model/view_options.h"
#include "app/study/spatial_qmap_request.h"
#include "engine/scene/scene_spec.h"

namespace avt::ui {

// The scene editor's whole edited scene (applied to the simulation at the next reset).
struct EditScene {
  SceneSpec scene;
};
struct SelectTarget {
  int index = 0;
};
struct TogglePlay {};
struct StepOnce {};
// Starts a new episode; applies the edited scene first when it changed and is valid.
struct ResetEpisode {};
// Throws the edits away: the editor shows the running scene again.
struct RevertScene {};
struct SetSpeed {
  double factor = 1.0;              // unitless
  bool as_fast_as_possible = false;
};
struct SwitchAgent {
  std::string spec;
};
struct TeleopKey {
  ManualKey key = ManualKey::W;
  bool down = false;
};
struct TeleopButton {
  int action = 0;  // 0..10, 0 = released
};
struct SetOrbit {
  OrbitCamera orbit;
};
struct SetView {
  ViewOptions view;
};
struct ToggleHelp {};
struct LoadScene {
  std::filesystem::path path;
};
struct SaveScene {
  std::filesystem::path path;
};
struct TakeScreenshot {};
struct RecordWindow {
  bool on = false;
};
struct RecordCamera {
  bool on = false;
};
struct ExportTrajectory {};
struct Quit {};
// The Study panel (docs/studio.md, "Study"): shown in place of the observer and plots.
struct ToggleStudy {};
// A spatial Q map of this moment: the tracked target swept over a grid at its attitude now.
struct SweepQmap {
  SpatialQmapRequest request;
  Eigen::Quaterniond q_C_T = Eigen::Quaterniond::Identity();  // the target's attitude now
  std::uint64_t seed = 0;                                      // the episode's
};
// The motion-pattern study of the running agent over the chosen patterns.
struct RunMotionStudy {
  std::vector<MotionPreset> patterns;
  bool held_out = false;   // the six held-out targets, else the current target
  int steps = 50;          // steps per pattern episode
};
struct CancelStudy {};
// Writes what the Study panel holds into `folder` (app/studio/study/study_dump.h).
struct DumpStudy {
  std::filesystem::path folder;
};
// Scene edits back and forward (Ctrl+Z, Ctrl+Shift+Z), or to an entry of the history list.
struct Undo {};
struct Redo {};
struct JumpToEdit {
  int index = 0;  // into UiModel::history().entries()
};
// Moves a target to p_C_T now, in the running episode (a click on a Q-map cell, a drag in
// the observer); not a scene edit.
struct PlaceTarget {
  Eigen::Vector3d p_C_T_m = Eigen::Vector3d(0, 0, 5);  // m
  int index = 0;
};
// Pushes a running target with a force while the observer's Ctrl+drag holds it (zero: let go).
struct PushTarget {
  int index = 0;
  Eigen::Vector3d force_I_N = Eigen::Vector3d::Zero();  // N in I
};

}  // namespace avt::ui

namespace avt {

using UiIntent = std::variant<ui::EditScene, ui::SelectTarget, ui::TogglePlay, ui::StepOnce, ui::ResetEpisode,
                              ui::RevertScene, ui::SetSpeed, ui::SwitchAgent, ui::TeleopKey, ui::TeleopButton,
                              ui::SetOrbit, ui::SetView, ui::ToggleHelp, ui::LoadScene, ui::SaveScene,
                              ui::TakeScreenshot, ui::RecordWindow, ui::RecordCamera, ui::ExportTrajectory,
                              ui::Quit, ui::ToggleStudy, ui::SweepQmap, ui::RunMotionStudy, ui::CancelStudy,
                              ui::DumpStudy, ui::PlaceTarget, ui::Undo, ui::Redo, ui::JumpToEdit,
                              ui::PushTarget>;

}  // namespace avt
