// The observer's view is lit by the episode's sky, like the chaser's camera: an eclipse darkens
// the target in both, and without a `lighting` block both keep the paper's sun.
#include "engine/env/observer_camera.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/env/environment.h"
#include "engine/env/view_constants.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

SceneSpec lit_box_scene(bool eclipsed) {
  SceneSpec scene = testing::box_scene({0, 0, 5}, {10, 20, 0});
  scene.lighting.emplace();
  scene.lighting->irradiance = 0.6;  // no channel clips
  scene.lighting->ambient = 0.05;
  if (eclipsed) scene.lighting->eclipse = {.start_s = 0, .end_s = 1000, .penumbra_s = 0};
  return scene;
}

// Mean red level of the tracked target's pixels in the observer's view of the reset frame.
double observer_target_mean(const SceneSpec& scene) {
  Environment env(scene);
  const StepResult& r = env.reset(1);
  ObserverCamera observer(env.world());
  const CameraImages& view = observer.render(r.info, env.state());
  const cv::Mat on_target = cv_view(view.mask) == kTrackedTargetId;
  EXPECT_GT(cv::countNonZero(on_target), 50) << "the observer sees the target";
  return cv::mean(cv_view(view.rgb), on_target)[0];
}

TEST(ObserverCamera, SeesTheEpisodesSky) {
  const double sunlit = observer_target_mean(lit_box_scene(false));
  const double eclipsed = observer_target_mean(lit_box_scene(true));
  // In the eclipse only the 5 % ambient is left.
  EXPECT_GT(sunlit, eclipsed + 30);
  EXPECT_LT(eclipsed, 0.2 * sunlit);
  // The paper's sky: the fixed sun, unaffected by any lighting field.
  SceneSpec paper = lit_box_scene(true);
  paper.lighting.reset();
  EXPECT_GT(observer_target_mean(paper), eclipsed + 30);
}

}  // namespace
}  // namespace avt
