#pragma once
// The Study panel (docs/studio.md, "Study"): what the agent has learnt, inside the studio.
// Shown in place of the observer and plots (F2 or the Study button). Works with any agent
// that reports Q-values for the Q views, and with any agent for the action statistics and
// the motion study:
//   - Q over time: actions x the last decisions (q_over_time_view.h);
//   - the spatial Q map of this moment, computed in the background (qmap_view.h);
//   - action statistics of this episode and since the start, per agent (action_stats_view.h);
//   - the motion-pattern study, in the background (motion_study_view.h);
//   - a progress line for the job in progress, and Dump, which writes everything with
//     `avt study`'s own writers into a folder (app/studio/study/study_dump.h).
#include <string>

#include "app/studio/panels/action_stats_view.h"
#include "app/studio/panels/layout.h"
#include "app/studio/panels/motion_study_view.h"
#include "app/studio/panels/panel_context.h"
#include "app/studio/panels/qmap_view.h"

namespace avt {

class StudyPanel {
 public:
  void draw(const PanelContext& ctx, const PanelRect& rect);

 private:
  void draw_progress(const PanelContext& ctx);
  void draw_dump(const PanelContext& ctx);

  QmapControls qmap_;
  ActionStatsControls actions_;
  MotionStudyControls motion_;
  char dump_folder_[512] = "";  // empty: the studio's output folder
};

}  // namespace avt
