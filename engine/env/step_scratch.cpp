#include "engine/env/step_scratch.h"

#include "engine/env/gpu_scene.h"

namespace avt {

StepScratch::StepScratch(const CompiledWorld& w)
    : physics(w.scene().chaser, w.target_models(), w.scene().orbit),
      camera_target(w.gpu().renderer.context(), w.render_intrinsics().width_px, w.render_intrinsics().height_px) {}

}  // namespace avt
