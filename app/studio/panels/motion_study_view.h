#pragma once
// The Study panel's motion-pattern study (paper Fig. 16, app/study/motion_study.h): choose
// patterns and targets, run it in the background, and see each pattern's action histogram
// and agreement beside its chance level, computed by the code behind `avt study motion`.
#include <array>

#include "app/studio/panels/panel_context.h"

namespace avt {

struct MotionStudyControls {
  std::array<bool, 6> patterns = {true, true, true, true, true, true};  // motion_patterns() order
  bool held_out = false;  // the six held-out targets, else the current one
  int steps = 50;         // steps per pattern episode
};

void draw_motion_study_view(const PanelContext& ctx, MotionStudyControls& controls, float width_px);

}  // namespace avt
