#include "engine/env/step_scratch.h"

#include "engine/env/gpu_scene.h"

namespace avt {

StepScratch::StepScratch(const CompiledWorld& w)
    : physics(w.scene().chaser, w.target_models(), w.scene().orbit),
      camera_target(w.gpu().renderer.context(), w.intrinsics().width_px, w.intrinsics().height_px) {}

}  // namespace avt
