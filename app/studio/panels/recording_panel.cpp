#include "app/studio/panels/recording_panel.h"

#include "app/studio/panels/panel_window.h"
#include "app/studio/widgets/named_widgets.h"

namespace avt {

void draw_recording_panel(const PanelContext& ctx, const PanelRect& rect) {
  PanelWindow window("Recording", rect, ImGuiWindowFlags_NoScrollbar);
  if (!window.visible()) return;
  const RecordingState& r = ctx.model.recording();
  if (named_button(ctx.widgets, "recording/window", r.window ? "Stop window MP4" : "Record window MP4"))
    ctx.emit(ui::RecordWindow{!r.window});
  ImGui::SameLine();
  if (named_button(ctx.widgets, "recording/camera", r.camera ? "Stop camera MP4" : "Record camera MP4"))
    ctx.emit(ui::RecordCamera{!r.camera});
  ImGui::SameLine();
  if (named_button(ctx.widgets, "recording/screenshot", "Screenshot")) ctx.emit(ui::TakeScreenshot{});
  if (named_button(ctx.widgets, "recording/trajectory", "Export trajectory CSV")) ctx.emit(ui::ExportTrajectory{});
  ImGui::SameLine();
  const SimSnapshot& s = ctx.snapshot;
  if (s.camera_recording) {
    ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "camera: %d frames", s.camera_video_frames);
    ImGui::SameLine();
  }
  if (r.window) ImGui::TextColored(ImVec4(1, 0.35f, 0.3f, 1), "REC window");
  ImGui::TextDisabled("to %s", ctx.model.output_dir().string().c_str());
}

}  // namespace avt
