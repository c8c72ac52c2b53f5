#pragma once
// What panels and keys ask for. Panels read the model and the latest snapshot and emit
// intents; UiModel::apply turns them into model changes and simulation commands. Panels never
// change the model or talk to the simulation themselves.
#include <filesystem>
#include <string>
#include <variant>

#include "agents/manual/manual_agent.h"
#include "app/studio/model/orbit_camera.h"
#include "app/studio/model/view_options.h"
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

}  // namespace avt::ui

namespace avt {

using UiIntent = std::variant<ui::EditScene, ui::SelectTarget, ui::TogglePlay, ui::StepOnce, ui::ResetEpisode,
                              ui::RevertScene, ui::SetSpeed, ui::SwitchAgent, ui::TeleopKey, ui::TeleopButton,
                              ui::SetOrbit, ui::SetView, ui::ToggleHelp, ui::LoadScene, ui::SaveScene,
                              ui::TakeScreenshot, ui::RecordWindow, ui::RecordCamera, ui::ExportTrajectory,
                              ui::Quit>;

}  // namespace avt
