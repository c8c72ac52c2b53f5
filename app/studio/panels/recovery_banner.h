#pragma once
// The offer a studio makes at start when a previous one died with unsaved edits
// (app/studio/model/scene_recovery.h): restore them into the editor, or discard them.
// Script names: "recovery/restore", "recovery/discard".
#include <optional>

#include "app/studio/model/scene_recovery.h"
#include "app/studio/panels/panel_context.h"

namespace avt {

class RecoveryBanner {
 public:
  explicit RecoveryBanner(std::optional<RecoveredScene> offered) : offered_(std::move(offered)) {}
  // Restore emits the recovered scene as an edit (it then runs at the next reset).
  void draw(const PanelContext& ctx);
  // While the offer stands, the recovery file must stay as the dead studio left it.
  bool pending() const { return offered_.has_value(); }

 private:
  std::optional<RecoveredScene> offered_;
};

}  // namespace avt
