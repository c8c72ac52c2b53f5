#include "engine/env/step_scratch.h"

#include "engine/env/gpu_scene.h"

namespace avt {

StepScratch::StepScratch(const CompiledWorld& w)
    : physics(w.scene().chaser, w.target_models()),
      camera_target((w.gpu().renderer.context().make_current(), w.render_intrinsics().width_px),
                    w.render_intrinsics().height_px) {}

}  // namespace avt
