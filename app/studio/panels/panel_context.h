#pragma once
// What every panel gets for one frame: the model and the latest snapshot to read, the world
// images as textures, the widget registry, and the list its intents go to.
#include <imgui.h>

#include <map>
#include <string>
#include <vector>

#include "app/studio/model/ui_intent.h"
#include "app/studio/model/ui_model.h"
#include "app/studio/sim/sim_snapshot.h"
#include "app/studio/study/study_results.h"
#include "app/studio/widgets/widget_registry.h"

namespace avt {

// A texture as ImGui sees it: an id and the image size.
struct TextureView {
  ImTextureID id{};
  int width_px = 0;
  int height_px = 0;
  bool empty() const { return width_px == 0 || height_px == 0; }
};

struct StudioTextures {
  TextureView camera;    // chaser camera RGB
  TextureView depth;     // chaser camera depth, colour-mapped
  TextureView observer;  // observer view
  std::map<std::string, TextureView> thumbnails;  // library model name -> thumbnail
  std::vector<TextureView> qmap;  // the Study panel's spatial Q maps: 11 actions, then greedy
};

struct PanelContext {
  const UiModel& model;
  const SimSnapshot& snapshot;
  const StudioTextures& textures;
  const StudyResults& study;  // the Study panel's results and the job in progress
  WidgetRegistry& widgets;
  std::vector<UiIntent>& intents;
  double ui_fps = 0;  // UI frames per second, measured

  void emit(UiIntent intent) const { intents.push_back(std::move(intent)); }
};

}  // namespace avt
