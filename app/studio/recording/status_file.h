#pragma once
// --status-file: the studio's state as JSON, rewritten every frame (atomically: a reader
// never sees half a file), so tests and tools can watch a running studio from outside.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "app/studio/model/ui_model.h"
#include "app/studio/sim/sim_snapshot.h"
#include "app/studio/study/study_worker.h"
#include "app/studio/widgets/widget_registry.h"

namespace avt {

struct StudioFrameInfo {
  long frame = 0;          // UI frames drawn
  double ui_fps = 0;       // UI frames per second, measured
  bool offscreen = false;
  int width_px = 0;        // px, framebuffer
  int height_px = 0;
  std::uint64_t commands_sent = 0;
  StudyProgressView study;  // the Study panel's background job
};

nlohmann::json studio_status(const StudioFrameInfo& frame, const UiModel& model, const SimSnapshot& snapshot,
                             const WidgetRegistry& widgets);
void write_status_file(const std::filesystem::path& path, const nlohmann::json& status);

}  // namespace avt
