// The sensor models inside the step (engine/env/step.cpp, read_out_sensors): what they leave
// alone without the block, their own random stream, snapshots and thread counts.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>
#include <type_traits>

#include "engine/env/action_set.h"
#include "engine/env/environment.h"
#include "engine/env/episode_seeds.h"
#include "engine/env/vector_env.h"
#include "engine/image/cv_image.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

// sum_i value_i x (i + 1) mod 2^64 over an image's values (floats by their bits).
template <class T, int C>
std::uint64_t checksum(const Image<T, C>& image) {
  const Image<T, C> packed = image.clone();
  std::uint64_t sum = 0;
  for (std::size_t i = 0; i < packed.value_count(); ++i) {
    std::uint64_t value;
    if constexpr (std::is_same_v<T, float>) {
      std::uint32_t bits;
      std::memcpy(&bits, &packed.data()[i], sizeof bits);
      value = bits;
    } else {
      value = packed.data()[i];
    }
    sum += value * (i + 1);
  }
  return sum;
}

struct Reference {
  const char* scene;      // tests/testdata/sensors/<scene>.json
  std::uint64_t seed;
  std::uint64_t rgb_sum;  // sum over the 13 frames (reset + 12 steps) of the rgb checksums
  std::uint64_t depth_sum;
  double p_C_T_m[3];      // m, the tracked target after the last step
};

// Made with main's engine at commit 5eb914d, before the sensors existed (a program linking its
// libavt_engine.a, with this file's checksum): 13 frames, the action of step n being n mod 11.
// No blur, blur 2 with actuator noise and delay, blur 1 in velocity mode.
const Reference kReferences[] = {
    {"baseline_satellite", 11, 1317196832511ULL, 1811032979950887661ULL,
     {0.35040247160941362, -0.56105997785925865, 5.9820274780504405}},
    {"baseline_perturbed_box", 12, 946507977511ULL, 2016553019102744353ULL,
     {1.1114380061626434, -0.59545035660266876, 6.0632111951708794}},
    {"baseline_rocket_velocity", 13, 447837415530ULL, 3912928337409211845ULL,
     {-2.474224328994751, 1.351608544588089, 3.2842455208301544}},
};

SceneSpec testdata_scene(const std::string& name) {
  return load_scene(testing::testdata("sensors/" + name + ".json"));
}

// 13 frames of a scene; the sums of their checksums and the tracked target at the end.
struct ReferenceRun {
  std::uint64_t rgb_sum = 0, depth_sum = 0;
  Eigen::Vector3d p_C_T_m = Eigen::Vector3d::Zero();
};

ReferenceRun run_reference_steps(const SceneSpec& scene, std::uint64_t seed) {
  Environment env(scene);
  ReferenceRun run;
  const StepResult* r = &env.reset(seed);
  for (int n = 0; n < 13; ++n) {
    if (n > 0) r = &env.step(command_from_action(n % 11, scene.chaser));
    run.rgb_sum += checksum(r->observation.rgb);
    run.depth_sum += checksum(r->observation.depth_m);
  }
  run.p_C_T_m = r->info.p_C_T_m;
  return run;
}

TEST(SensorReadout, ASceneWithoutTheBlockStepsBitIdenticalToBeforeIt) {
  for (const Reference& ref : kReferences) {
    SceneSpec scene = testdata_scene(ref.scene);
    // Without the block, and with a block whose models are off (randomisation drawing all the same).
    SceneSpec models_off = scene;
    models_off.sensors.camera.read_noise_levels = 9;
    models_off.sensors.depth.max_range_m = 1;
    models_off.sensors.randomise.enabled = true;
    // The references were stepped by main's GCC release build before the sensors existed; another
    // compiler (the clang sanitizer build) rounds Bullet's floating point its own way, so there
    // the two scenes are held to each other instead.
#if defined(__clang__)
    const ReferenceRun expected = run_reference_steps(scene, ref.seed);
#else
    const ReferenceRun expected{ref.rgb_sum, ref.depth_sum, Eigen::Vector3d(ref.p_C_T_m[0], ref.p_C_T_m[1], ref.p_C_T_m[2])};
#endif
    for (const SceneSpec* s : {&scene, &models_off}) {
      const ReferenceRun run = run_reference_steps(*s, ref.seed);
      const char* which = s == &scene ? "no block" : "models off";
      EXPECT_EQ(run.rgb_sum, expected.rgb_sum) << ref.scene << ", " << which;
      EXPECT_EQ(run.depth_sum, expected.depth_sum) << ref.scene << ", " << which;
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(run.p_C_T_m[k], expected.p_C_T_m[k]) << ref.scene << ", " << which << ", axis " << k;
    }
  }
}

TEST(SensorReadout, RandomisationDrawsNewSensorValuesAtEachResetFromTheSeed) {
  SceneSpec scene = testing::box_scene();
  scene.sensors.camera.enabled = true;
  scene.sensors.randomise.enabled = true;
  Environment env(scene);
  env.reset(1);
  const SensorState first = env.state().sensors;
  env.reset(2);
  const SensorState second = env.state().sensors;
  env.reset(1);
  EXPECT_EQ(env.state().sensors.gain, first.gain);
  EXPECT_EQ(env.state().sensors.read_noise_levels, first.read_noise_levels);
  EXPECT_NE(second.gain, first.gain);
  EXPECT_NE(second.depth_k_per_m, first.depth_k_per_m);
}

// The box facing the camera with every sensor model and perturbation on.
SceneSpec sensed_box_scene() {
  SceneSpec scene = testing::perturbed_box_scene();
  scene.sensors.camera.enabled = true;
  scene.sensors.camera.exposure = ExposureMode::Auto;
  scene.sensors.depth.enabled = true;
  scene.sensors.randomise.enabled = true;
  return scene;
}

TEST(SensorReadout, SensorsChangeTheObservationAndNoOtherDraw) {
  const SceneSpec plain = testing::perturbed_box_scene();
  const SceneSpec sensed = sensed_box_scene();
  Environment a(plain), b(sensed);
  a.reset(21);
  b.reset(21);
  double rgb_difference = 0, depth_difference = 0;
  for (int n = 1; n <= 15; ++n) {
    const ChaserCommand c = command_from_action(n % 11, plain.chaser);
    const StepResult& ra = a.step(c);
    const StepResult& rb = b.step(c);
    // Actuator noise and delay come from the episode's generator, untouched by the sensors.
    EXPECT_EQ(ra.info.noise_factor, rb.info.noise_factor) << n;
    EXPECT_EQ(ra.info.delay_s, rb.info.delay_s) << n;
    EXPECT_EQ(ra.info.p_C_T_m, rb.info.p_C_T_m) << n;
    EXPECT_EQ(checksum(ra.info.mask), checksum(rb.info.mask)) << n;
    rgb_difference += cv::norm(cv_view(ra.observation.rgb), cv_view(rb.observation.rgb), cv::NORM_L1);
    depth_difference += cv::norm(cv_view(ra.observation.depth_m), cv_view(rb.observation.depth_m), cv::NORM_L1);
  }
  EXPECT_GT(rgb_difference, 0);
  EXPECT_GT(depth_difference, 0);
}

TEST(SensorReadout, ARestoredSnapshotGivesTheSameNoisyFrames) {
  const SceneSpec scene = sensed_box_scene();
  Environment env(scene);
  env.reset(5);
  for (int n = 1; n <= 6; ++n) env.step(command_from_action(n % 11, scene.chaser));
  const EpisodeState snapshot = env.state();
  std::vector<std::uint64_t> first, second;
  for (int n = 1; n <= 6; ++n) {
    const StepResult& r = env.step(command_from_action(3, scene.chaser));
    first.push_back(checksum(r.observation.rgb) ^ checksum(r.observation.depth_m));
  }
  env.restore(snapshot);
  for (int n = 1; n <= 6; ++n) {
    const StepResult& r = env.step(command_from_action(3, scene.chaser));
    second.push_back(checksum(r.observation.rgb) ^ checksum(r.observation.depth_m));
  }
  EXPECT_EQ(first, second);
}

TEST(SensorReadout, OneEnvironmentReadsOutTheSameFramesOnOneThreadOrSeveral) {
  // The read-out's rows run on OpenCV's pool (engine/sensors/row_stripes.h); a lone environment
  // is where they really split (inside VectorEnv they run in turn).
  SceneSpec scene = sensed_box_scene();
  scene.sensors.camera.saturation_level = 40;  // clipping and blooming on every frame
  const int threads_before = cv::getNumThreads();
  std::vector<std::vector<std::uint64_t>> runs;
  for (const int threads : {1, 2, 4}) {
    cv::setNumThreads(threads);
    Environment env(scene);
    const StepResult* r = &env.reset(21);
    std::vector<std::uint64_t> values;
    for (int n = 0; n < 5; ++n) {
      if (n > 0) r = &env.step(command_from_action(n % 11, scene.chaser));
      values.insert(values.end(), {checksum(r->observation.rgb), checksum(r->observation.depth_m)});
    }
    runs.push_back(values);
  }
  cv::setNumThreads(threads_before);
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
}

TEST(SensorReadout, TheSameSeedGivesTheSameNoisyFramesForAnyThreadCount) {
  SceneSpec scene = sensed_box_scene();
  scene.targets[0].initial.random = true;
  scene.episode.max_steps = 4;  // autoresets inside the run
  const int threads_before = cv::getNumThreads();
  std::vector<std::vector<std::uint64_t>> runs;
  for (const int threads : {1, 2}) {
    cv::setNumThreads(threads);
    VectorEnv vec(scene, 4);
    vec.reset(8);
    std::vector<std::uint64_t> values;
    for (int step = 0; step < 9; ++step) {
      std::vector<ChaserCommand> commands;
      for (int i = 0; i < 4; ++i) commands.push_back(command_from_action((step + i) % 11, scene.chaser));
      vec.step(commands);
      for (int i = 0; i < 4; ++i)
        values.insert(values.end(), {checksum(vec.result(i).observation.rgb),
                                     checksum(vec.result(i).observation.depth_m)});
    }
    runs.push_back(values);
  }
  cv::setNumThreads(threads_before);
  EXPECT_EQ(runs[0], runs[1]);
  // And a single environment with the same episode seed sees the same first frame.
  Environment single(scene);
  VectorEnv vec(scene, 2);
  vec.reset(8);
  EXPECT_EQ(checksum(single.reset(VectorEnv::episode_seed(8, 1, 0)).observation.rgb),
            checksum(vec.result(1).observation.rgb));
}

// The box's 2 x 1 m face towards the camera, rendered, then read by the depth model: the
// spread of (sensed - rendered) over its pixels is sigma0 + k z^2 within 10 %.
TEST(SensorReadout, RenderedPlateDepthNoiseAt5And10MetresMatchesTheModel) {
  for (const double z_face : {5.0, 10.0}) {
    SceneSpec scene = testing::box_scene({0, 0, z_face + 0.25});  // the box is 0.5 m deep
    scene.sensors.depth.enabled = true;
    scene.sensors.depth.noise_k_per_m = 0.002;
    Environment env(scene);
    const StepResult& r = env.reset(1);
    const cv::Mat truth = cv_view(env.state().frame.raw.depth_m), sensed = cv_view(r.observation.depth_m);
    const cv::Mat face = cv_view(r.info.mask) > 0;
    const int face_px = cv::countNonZero(face);
    ASSERT_GT(face_px, 500);
    cv::Mat returned = face & (sensed > 0);
    EXPECT_GE(cv::countNonZero(returned), 0.99 * face_px) << z_face;  // almost every pixel returns
    cv::Mat error;
    cv::subtract(sensed, truth, error, cv::noArray(), CV_64F);
    cv::Scalar mean, stddev;
    cv::meanStdDev(error, mean, stddev, returned);
    const double model = scene.sensors.depth.noise_floor_m + scene.sensors.depth.noise_k_per_m * z_face * z_face;
    EXPECT_NEAR(stddev[0], model, 0.1 * model) << z_face;
    // Beyond the maximum range nothing returns.
    scene.sensors.depth.max_range_m = z_face - 0.5;
    Environment short_range(scene);
    EXPECT_EQ(cv::countNonZero(cv_view(short_range.reset(1).observation.depth_m)), 0) << z_face;
  }
}

TEST(SensorReadout, TheSensorStreamIsApartFromTheEpisodesOwn) {
  EXPECT_NE(sensor_seed(0), 0u);
  EXPECT_NE(sensor_seed(1), sensor_seed(2));
  for (std::uint64_t seed : {0ULL, 1ULL, 42ULL}) EXPECT_NE(sensor_seed(seed), seed);
}

}  // namespace
}  // namespace avt
