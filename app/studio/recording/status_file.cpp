#include "app/studio/recording/status_file.h"

#include "engine/io/atomic_file.h"
#include "engine/scene/scene_json.h"

namespace avt {

namespace {
nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json history_json(const EditHistory& h) {
  nlohmann::json labels = nlohmann::json::array();
  for (const EditEntry& e : h.entries()) labels.push_back(e.label);
  return {{"labels", labels}, {"current", h.current()}};
}
}  // namespace

nlohmann::json studio_status(const StudioFrameInfo& f, const UiModel& m, const SimSnapshot& s,
                             const WidgetRegistry& widgets) {
  nlohmann::json widget_rects = nlohmann::json::object();
  for (const auto& [name, r] : widgets.widgets()) widget_rects[name] = {r.x, r.y, r.width, r.height};
  return {
      {"frame", f.frame},
      {"ui_fps", f.ui_fps},
      {"offscreen", f.offscreen},
      {"window_px", {f.width_px, f.height_px}},
      {"sim",
       {{"playing", s.playing},
        {"speed", s.speed},
        {"as_fast_as_possible", s.as_fast_as_possible},
        {"step", s.step},
        {"time_s", s.time_s},
        {"steps_per_s", s.steps_per_s},
        {"reward", s.reward},
        {"episode_return", s.episode_return},
        {"seed", s.seed},
        {"episodes", s.episodes},
        {"ael", s.ael},
        {"aer", s.aer},
        {"agent", s.agent_spec},
        {"agent_name", s.agent_name},
        {"action", s.action},
        {"in_view", s.info.in_view},
        {"error_m", s.info.error_m},
        {"p_C_T_m", vec(s.info.p_C_T_m)},
        {"chaser_p_I_m", vec(s.info.chaser.p_I_m)},
        {"target_p_I_m", s.info.targets.empty() ? vec(Eigen::Vector3d::Zero()) : vec(s.info.targets[0].p_I_m)},
        {"chaser_v_I_mps", vec(s.info.chaser.v_I_mps)},
        {"tracker_box_px", {s.telemetry.box.x, s.telemetry.box.y, s.telemetry.box.width, s.telemetry.box.height}},
        {"has_estimate", s.telemetry.has_estimate},
        {"scene", s.scene_name},
        {"targets", s.target_count},
        {"camera_recording", s.camera_recording},
        {"commands_applied", s.commands_applied},
        {"push_I_N", vec(s.info.push_I_N)},
        {"delta_v_mps", s.info.delta_v_mps},
        {"propellant_kg", s.propellant_kg},
        {"sun_direction_I", vec(s.sky.sun_direction_I)},
        {"message", s.message.text}}},
      {"ui",
       {{"playing", m.playing()},
        {"agent", m.agent_spec()},
        {"selection", m.selection()},
        {"draft_targets", m.draft().targets.size()},
        {"draft_pending", m.draft_pending()},
        {"unsaved_edits", m.unsaved_edits()},
        {"draft", scene_to_json(m.draft())},
        {"history", history_json(m.history())},
        {"draft_refusal", m.draft_refusal()},
        {"help", m.view().help},
        {"orbit", {{"yaw_deg", m.orbit().yaw_deg}, {"pitch_deg", m.orbit().pitch_deg},
                   {"distance_m", m.orbit().distance_m}}},
        {"recording_window", m.recording().window},
        {"recording_camera", m.recording().camera},
        {"screenshots", m.recording().screenshots},
        {"message", m.message()},
        {"message_is_error", m.message_is_error()},
        {"commands_sent", f.commands_sent}}},
      {"observer",
       {{"p_I_m", vec(s.T_I_O.translation())},
        {"z_axis_I", vec(s.T_I_O.linear().col(2))},
        {"fx_px", s.observer.fx},
        {"width_px", s.observer.width_px}}},
      {"study",
       {{"open", m.view().study},
        {"busy", f.study.busy},
        {"what", f.study.what},
        {"done", f.study.done},
        {"total", f.study.total}}},
      {"widgets", widget_rects},
  };
}

void write_status_file(const std::filesystem::path& path, const nlohmann::json& status) {
  write_file_atomically(path, status.dump() + "\n");
}

}  // namespace avt
