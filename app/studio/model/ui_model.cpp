// The UI model: intents in, model changes and simulation commands out.
//
// [SECTION] index
//   apply(), messages, output names, the draft's bookkeeping (set_draft, scene_refused)
//   on(...)            one handler per intent, in UiIntent's order: edit, select, play, step,
//                      reset (applies the draft), revert, speed, agent, teleop, observer, view,
//                      help, load, save, screenshot, window and camera videos, trajectory, quit
#include "app/studio/model/ui_model.h"

#include <algorithm>
#include <cstdio>

#include "app/studio/model/scene_edits.h"
#include "engine/env/compiled_world.h"
#include "engine/io/input_error.h"
#include "engine/scene/scene_json.h"

namespace avt {

UiModel::UiModel(const SceneSpec& scene, std::string agent_spec, std::filesystem::path output_dir)
    : draft_(scene),
      history_(scene),
      saved_(scene),
      running_(scene),
      draft_refusal_(scene_refusal(scene)),
      agent_spec_(std::move(agent_spec)),
      output_dir_(std::move(output_dir)) {}

void UiModel::apply(const UiIntent& intent, UiEffects& effects) {
  std::visit([&](const auto& i) { on(i, effects); }, intent);
}

void UiModel::set_message(std::string text, bool error) {
  message_ = std::move(text);
  message_is_error_ = error;
}

std::filesystem::path UiModel::numbered_output(const std::string& stem, int number, const std::string& extension) const {
  char name[256];
  std::snprintf(name, sizeof name, "%s-%03d.%s", stem.c_str(), number, extension.c_str());
  return output_dir_ / name;
}

bool UiModel::unsaved_edits() const { return !same_scene(draft_, saved_); }

void UiModel::scene_refused() {
  running_ = previous_running_;
  draft_pending_ = !same_scene(draft_, running_);
}

void UiModel::follow_simulation(bool playing, const std::string& agent_spec) {
  playing_ = playing;
  agent_spec_ = agent_spec;
}

void UiModel::set_draft(const SceneSpec& scene) {
  draft_ = scene;
  draft_refusal_ = scene_refusal(draft_);
  draft_pending_ = !same_scene(draft_, running_);
  selection_ = std::clamp(selection_, 0, std::max(0, static_cast<int>(draft_.targets.size()) - 1));
}

void UiModel::edit_draft(const SceneSpec& scene, const std::string& label) {
  set_draft(scene);
  history_.record(draft_, frame_, label);
}

void UiModel::show_history_step(const char* verb) {
  const EditEntry& entry = history_.entries()[static_cast<std::size_t>(history_.current())];
  set_draft(entry.scene);
  set_message(std::string(verb) + ": at \"" + entry.label + "\" (" + std::to_string(history_.current()) + " of " +
                  std::to_string(history_.entries().size() - 1) + " edits)",
              false);
}

void UiModel::apply_live(UiEffects& e) {
  if (!draft_pending_ || !draft_refusal_.empty() || !differs_only_in_sky(draft_, running_)) return;
  previous_running_ = running_;
  running_ = draft_;
  draft_pending_ = false;
  e.sim.push_back(sim::ChangeSky{draft_});
}

void UiModel::on(const ui::EditScene& i, UiEffects& e) {
  edit_draft(i.scene);
  apply_live(e);
}

void UiModel::on(const ui::SelectTarget& i, UiEffects&) {
  if (i.index >= 0 && i.index < static_cast<int>(draft_.targets.size())) selection_ = i.index;
}

void UiModel::on(const ui::TogglePlay&, UiEffects& e) {
  playing_ = !playing_;
  e.sim.push_back(sim::Play{playing_});
}

void UiModel::on(const ui::StepOnce&, UiEffects& e) {
  // Stepping is for a paused simulation (MuJoCo's right arrow).
  if (!playing_) e.sim.push_back(sim::Step{});
}

void UiModel::on(const ui::ResetEpisode&, UiEffects& e) {
  // A refused draft is never sent: the simulation keeps the scene it has.
  if (!draft_refusal_.empty()) {
    set_message(draft_refusal_, true);
    return;
  }
  sim::Reset reset{std::nullopt, draft_.seed};
  if (draft_pending_) {
    reset.scene = draft_;
    previous_running_ = running_;
    running_ = draft_;
    draft_pending_ = false;
  }
  e.sim.push_back(reset);
  set_message("reset: " + draft_.name + ", seed " + std::to_string(draft_.seed), false);
}

void UiModel::on(const ui::RevertScene&, UiEffects&) { edit_draft(running_, "revert edits"); }

void UiModel::on(const ui::SetSpeed& i, UiEffects& e) {
  speed_ = i.factor;
  as_fast_as_possible_ = i.as_fast_as_possible;
  e.sim.push_back(sim::Speed{i.factor, i.as_fast_as_possible});
}

void UiModel::on(const ui::SwitchAgent& i, UiEffects& e) {
  agent_spec_ = i.spec;
  e.sim.push_back(sim::SwitchAgent{i.spec});
}

void UiModel::on(const ui::TeleopKey& i, UiEffects& e) { e.sim.push_back(sim::TeleopKey{i.key, i.down}); }

void UiModel::on(const ui::TeleopButton& i, UiEffects& e) { e.sim.push_back(sim::TeleopButton{i.action}); }

void UiModel::on(const ui::SetOrbit& i, UiEffects& e) {
  if (i.orbit == orbit_) return;
  orbit_ = i.orbit;
  e.sim.push_back(sim::Observer{orbit_});
}

void UiModel::on(const ui::SetView& i, UiEffects&) { view_ = i.view; }

void UiModel::on(const ui::ToggleHelp&, UiEffects&) { view_.help = !view_.help; }

void UiModel::on(const ui::LoadScene& i, UiEffects& e) {
  // A bad file is reported like `avt scene validate` reports it; the current scene stays.
  try {
    edit_draft(load_scene(i.path), "load " + i.path.string());
    saved_ = draft_;
  } catch (const InputError& error) {
    set_message(std::string("error: ") + error.what(), true);
    return;
  }
  on(ui::ResetEpisode{}, e);
}

void UiModel::on(const ui::SaveScene& i, UiEffects&) {
  if (!draft_refusal_.empty()) {
    set_message(draft_refusal_, true);
    return;
  }
  try {
    // Relative mesh paths are rewritten for the new folder; the draft then names the file.
    const SceneSpec saved = rebased_scene(draft_, i.path);
    save_scene(saved, i.path);
    edit_draft(saved, "save " + i.path.string());
    saved_ = saved;
    set_message("saved " + i.path.string(), false);
  } catch (const std::exception& error) {
    set_message(std::string("runtime error: ") + error.what(), true);
  }
}

void UiModel::on(const ui::TakeScreenshot&, UiEffects& e) {
  e.screenshots.push_back(numbered_output("screenshot", ++recording_.screenshots, "png"));
}

void UiModel::on(const ui::RecordWindow& i, UiEffects& e) {
  if (i.on == recording_.window) return;
  recording_.window = i.on;
  if (i.on)
    e.start_window_video = numbered_output("window", ++recording_.window_videos, "mp4");
  else
    e.stop_window_video = true;
}

void UiModel::on(const ui::RecordCamera& i, UiEffects& e) {
  if (i.on == recording_.camera) return;
  recording_.camera = i.on;
  sim::CameraVideo video;
  if (i.on) video.path = numbered_output("camera", ++recording_.camera_videos, "mp4");
  e.sim.push_back(video);
}

void UiModel::on(const ui::ExportTrajectory&, UiEffects& e) {
  e.sim.push_back(sim::ExportTrajectory{numbered_output("trajectory", ++recording_.trajectories, "csv")});
}

void UiModel::on(const ui::Quit&, UiEffects& e) { e.quit = true; }

void UiModel::on(const ui::ToggleStudy&, UiEffects&) { view_.study = !view_.study; }

void UiModel::on(const ui::SweepQmap& i, UiEffects& e) {
  // The scene and agent as they run now (not the draft): the map is of this moment.
  e.study_job = SpatialSweepJob{running_, agent_spec_, i.request, i.q_C_T, i.seed};
}

void UiModel::on(const ui::RunMotionStudy& i, UiEffects& e) {
  MotionStudyOptions o;
  o.agent = agent_spec_;
  o.patterns = i.patterns;
  o.targets = i.held_out ? "eval" : "scene";
  o.actuator = to_string(running_.chaser.actuator);
  o.steps = i.steps;
  // The current target is the selected one: it goes first, as the study takes target 0.
  SceneSpec base = running_;
  if (selection_ > 0 && selection_ < static_cast<int>(base.targets.size()))
    std::swap(base.targets[0], base.targets[static_cast<std::size_t>(selection_)]);
  e.study_job = MotionStudyJob{base, o};
}

void UiModel::on(const ui::CancelStudy&, UiEffects& e) { e.cancel_study = true; }

void UiModel::on(const ui::DumpStudy& i, UiEffects& e) { e.study_dump = i.folder.empty() ? output_dir_ : i.folder; }

void UiModel::on(const ui::PlaceTarget& i, UiEffects& e) { e.sim.push_back(sim::PlaceTarget{i.index, i.p_C_T_m}); }

void UiModel::on(const ui::PushTarget& i, UiEffects& e) { e.sim.push_back(sim::PushTarget{i.index, i.force_I_N}); }

void UiModel::on(const ui::Undo&, UiEffects& e) {
  if (!history_.can_undo()) return set_message("nothing to undo", false);
  history_.undo();
  show_history_step("undo");
  apply_live(e);
}

void UiModel::on(const ui::Redo&, UiEffects& e) {
  if (!history_.can_redo()) return set_message("nothing to redo", false);
  history_.redo();
  show_history_step("redo");
  apply_live(e);
}

void UiModel::on(const ui::JumpToEdit& i, UiEffects& e) {
  history_.jump_to(i.index);
  show_history_step("history");
  apply_live(e);
}

}  // namespace avt
