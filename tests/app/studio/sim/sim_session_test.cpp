// The simulation side of the studio, driven directly (on the test's thread, where the
// environment's OSMesa context then lives): commands change the episode as the UI expects.
#include "app/studio/sim/sim_session.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "app/studio/model/ui_model.h"
#include "engine/env/episode_seeds.h"
#include "engine/image/cv_image.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

using testing::box_scene;

SimSnapshot snapshot_of(SimSession& session) {
  SimSnapshot s;
  session.fill(s, 0);
  return s;
}

TEST(SimSession, EditedSceneAppliedByResetRebuildsTheWorld) {
  SimSession session(box_scene(), "manual", 1);
  UiModel model(box_scene(), "manual", std::filesystem::temp_directory_path());
  SceneSpec edited = model.draft();
  edited.targets[0].initial.p_C_T_m = {0.5, 0, 7};
  UiEffects effects;
  model.apply(ui::EditScene{edited}, effects);
  model.apply(ui::ResetEpisode{}, effects);
  for (const SimCommand& c : effects.sim) session.apply(c);
  EXPECT_EQ(session.environment().world()->scene().targets[0].initial.p_C_T_m, Eigen::Vector3d(0.5, 0, 7));
  EXPECT_TRUE(session.environment().last().info.p_C_T_m.isApprox(Eigen::Vector3d(0.5, 0, 7), 1e-4));
  EXPECT_EQ(snapshot_of(session).step, 0);
}

TEST(SimSession, HeldTeleopKeyThrustsEveryStepInForceMode) {
  SimSession session(box_scene(), "manual", 1);
  session.apply(sim::TeleopKey{ManualKey::W, true});
  for (int i = 0; i < 10; ++i) session.step();
  const double v_after_10 = session.environment().last().info.chaser.v_I_mps.z();
  // 50 N on 113.9 kg for 1 s.
  EXPECT_NEAR(v_after_10, 50.0 / 113.9, 1e-3);
  session.apply(sim::TeleopKey{ManualKey::W, false});
  for (int i = 0; i < 5; ++i) session.step();
  EXPECT_NEAR(session.environment().last().info.chaser.v_I_mps.z(), v_after_10, 1e-6);
  EXPECT_EQ(snapshot_of(session).action, 0);
}

// The spend the status bar and the delta-v plot show: |F| / m dt while the thruster fires,
// nothing while the chaser coasts, the rocket equation's propellant, and zero after a reset.
TEST(SimSession, SnapshotCarriesTheEpisodesDeltaVAndPropellant) {
  SimSession session(box_scene(), "manual", 1);
  session.apply(sim::TeleopKey{ManualKey::W, true});
  for (int i = 0; i < 10; ++i) session.step();
  session.apply(sim::TeleopKey{ManualKey::W, false});
  for (int i = 0; i < 5; ++i) session.step();
  const SimSnapshot s = snapshot_of(session);
  const double expected_mps = 50.0 / 113.9;  // 50 N on 113.9 kg for 1 s
  EXPECT_NEAR(s.info.delta_v_mps, expected_mps, 1e-6);
  const ChaserSpec& chaser = session.environment().world()->scene().chaser;
  EXPECT_NEAR(s.propellant_kg, chaser.mass_kg * (1 - std::exp(-expected_mps / (chaser.isp_s * 9.80665))), 1e-9);
  ASSERT_EQ(s.series.delta_v_mps.size(), 16u);  // the reset row and 15 steps
  EXPECT_EQ(s.series.delta_v_mps.front(), 0.0f);
  EXPECT_NEAR(s.series.delta_v_mps[5], expected_mps / 2, 1e-5);
  EXPECT_EQ(s.series.delta_v_mps[10], s.series.delta_v_mps.back());
  session.apply(sim::Reset{std::nullopt, 2});
  EXPECT_EQ(snapshot_of(session).info.delta_v_mps, 0.0);
}

TEST(SimSession, SwitchingTheAgentKeepsTheRunningEpisode) {
  SimSession session(box_scene(), "manual", 1);
  for (int i = 0; i < 3; ++i) session.step();
  session.apply(sim::SwitchAgent{"pbvs:kcf"});
  session.step();
  const SimSnapshot s = snapshot_of(session);
  EXPECT_EQ(s.step, 4);
  EXPECT_EQ(s.agent_spec, "pbvs:kcf");
  EXPECT_EQ(s.agent_name, "pbvs-kcf");
  EXPECT_GT(s.telemetry.box.area(), 0);  // the box target sits in front of the camera
}

TEST(SimSession, UnknownAgentIsRefusedWithTheRegistryMessage) {
  SimSession session(box_scene(), "manual", 1);
  session.apply(sim::SwitchAgent{"bogus"});
  const SimSnapshot s = snapshot_of(session);
  EXPECT_EQ(s.agent_spec, "manual");
  EXPECT_TRUE(s.message.error);
  EXPECT_NE(s.message.text.find("error: command line: --agent: unknown agent \"bogus\""), std::string::npos)
      << s.message.text;
}

// A reset to the box scene with `mesh_path` instead is refused with a message holding `says`;
// the old world stays and still steps.
void expect_mesh_refused(const std::string& mesh_path, const std::string& says) {
  SimSession session(box_scene(), "manual", 1);
  SceneSpec broken = box_scene();
  broken.targets[0].mesh_path = mesh_path;
  session.apply(sim::Reset{broken, 2});
  const SimSnapshot s = snapshot_of(session);
  EXPECT_TRUE(s.message.error);
  EXPECT_NE(s.message.text.find("$.targets[0].mesh_path"), std::string::npos) << s.message.text;
  EXPECT_NE(s.message.text.find(says), std::string::npos) << s.message.text;
  EXPECT_EQ(session.environment().world()->scene().targets[0].mesh_path, "box.obj");
  EXPECT_EQ(s.scene_refusals, 1u);
  session.step();
  EXPECT_EQ(session.environment().last().observation.step, 1);
}

TEST(SimSession, MissingMeshKeepsTheOldWorldAndNamesTheField) {
  expect_mesh_refused("no_such_mesh.obj", "mesh file not found");
}

// A mesh that crashes the importer (tests/testdata/malformed) is refused like a missing one:
// the import runs in a child process, so the studio survives it and keeps its world.
TEST(SimSession, AMeshThatCrashesTheImporterKeepsTheOldWorld) {
  expect_mesh_refused("malformed/body_cut_after_header.ply", "the importer crashed");
}

TEST(SimSession, FinishedEpisodesFeedTheSessionAelAndTheNextSeed) {
  SceneSpec scene = box_scene();
  scene.episode.max_steps = 5;
  SimSession session(scene, "idle", 7);
  for (int i = 0; i < 5; ++i) session.step();
  EXPECT_TRUE(snapshot_of(session).ended);
  session.step();  // starts the next episode
  const SimSnapshot s = snapshot_of(session);
  EXPECT_EQ(s.episodes, 1);
  EXPECT_DOUBLE_EQ(s.ael, 5);
  EXPECT_EQ(s.step, 0);
  // The run's next episode, derived as everywhere else (engine/env/episode_seeds.h).
  EXPECT_EQ(s.seed, stream_seed(7, 1));
}

TEST(SimSession, SingleStepsAreForAPausedSimulation) {
  SimSession session(box_scene(), "idle", 1);
  session.apply(sim::Step{});
  EXPECT_EQ(session.environment().last().observation.step, 1);
  session.apply(sim::Play{true});
  session.apply(sim::Step{});
  EXPECT_EQ(session.environment().last().observation.step, 1);
}

TEST(SimSession, ExportedTrajectoryHasTheResetRowAndOneRowPerStep) {
  SimSession session(box_scene(), "idle", 1);
  for (int i = 0; i < 4; ++i) session.step();
  const std::filesystem::path csv =
      std::filesystem::temp_directory_path() / ("avt_studio_trajectory_test-" + std::to_string(getpid()) + ".csv");
  session.apply(sim::ExportTrajectory{csv});
  std::ifstream in(csv);
  int lines = 0;
  for (std::string line; std::getline(in, line);) ++lines;
  EXPECT_EQ(lines, 1 + 1 + 4);  // header, reset row, steps
  std::filesystem::remove(csv);
}

TEST(SimSession, SnapshotHoldsTheImagesAndTheObserverPoseItWasDrawnFrom) {
  SimSession session(box_scene(), "manual", 1);
  OrbitCamera orbit;
  orbit.yaw_deg = 10;
  session.apply(sim::Observer{orbit});
  const SimSnapshot s = snapshot_of(session);
  EXPECT_EQ(s.camera_rgb.size(), cv::Size(256, 256));
  EXPECT_EQ(s.depth_color.size(), cv::Size(256, 256));
  EXPECT_FALSE(s.observer_rgb.empty());
  EXPECT_EQ(s.observer_mask.size(), s.observer_rgb.size());
  const Eigen::Vector3d follow = (s.info.chaser.p_I_m + s.info.targets[0].p_I_m) / 2;
  EXPECT_TRUE(s.T_I_O.isApprox(orbit.pose(follow)));
  // The box (mask id 1) shows up in the observer view.
  EXPECT_GT(cv::countNonZero(s.observer_mask == 1), 0);
  EXPECT_GT(cv::countNonZero(s.observer_mask), 0);
}

// The camera video holds the chaser camera's frames, one per step, in the right colour order:
// the last decoded frame matches the last observation, and not its channel-swapped copy.
TEST(SimSession, CameraVideoHoldsEachStepsCameraFrame) {
  SimSession session(box_scene(), "idle", 1);
  const std::filesystem::path video =
      std::filesystem::temp_directory_path() / ("avt_studio_camera_test-" + std::to_string(getpid()) + ".mp4");
  session.apply(sim::CameraVideo{video});
  for (int i = 0; i < 5; ++i) session.step();
  const cv::Mat rgb = cv_view(session.environment().last().observation.rgb).clone();
  session.apply(sim::CameraVideo{});

  cv::VideoCapture in(video.string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  int frames = 0;
  cv::Mat last_bgr;
  for (cv::Mat f; in.read(f); ++frames) f.copyTo(last_bgr);
  EXPECT_EQ(frames, 5);
  ASSERT_EQ(last_bgr.size(), rgb.size());
  cv::Mat expected_bgr;
  cv::cvtColor(rgb, expected_bgr, cv::COLOR_RGB2BGR);
  // The scene must tell the orders apart for the check to mean anything.
  const cv::Scalar mean_rgb = cv::mean(rgb);
  ASSERT_GT(std::abs(mean_rgb[0] - mean_rgb[2]), 2.0) << "red and blue means coincide: the check cannot fail";
  const double error = cv::norm(last_bgr, expected_bgr, cv::NORM_L1) / double(rgb.total() * 3);
  const double swapped_error = cv::norm(last_bgr, rgb, cv::NORM_L1) / double(rgb.total() * 3);
  EXPECT_LT(error, 4.0);  // H.264 at the writer's quality: a few levels per value
  EXPECT_LT(error, swapped_error);
  std::filesystem::remove(video);
}

}  // namespace
}  // namespace avt

namespace avt {
namespace {

// The tracked target's mean grey level in the observation.
double target_mean(const StepResult& r) {
  return cv::mean(cv_view(r.observation.rgb), cv_view(r.info.mask) == 1)[0];
}

TEST(SimSession, LiveLightingEditRendersTheNextFrameUnderTheNewSun) {
  SceneSpec front = box_scene({0, 0, 5}, {10, 20, 0});
  front.lighting.emplace();
  front.lighting->sun_azimuth_deg = 0;  // behind the camera: the faces it sees are lit
  front.lighting->sun_elevation_deg = 0;
  SimSession session(front, "manual", 1);
  UiModel model(front, "manual", std::filesystem::temp_directory_path());
  session.step();
  session.step();
  const double front_level = target_mean(session.environment().last());
  // The sun behind the target, through the editor's path.
  SceneSpec back = model.draft();
  back.lighting->sun_azimuth_deg = 180;
  UiEffects effects;
  model.apply(ui::EditScene{back}, effects);
  ASSERT_EQ(effects.sim.size(), 1u);
  for (const SimCommand& c : effects.sim) session.apply(c);
  const StepResult& now = session.environment().last();
  EXPECT_EQ(now.observation.step, 2) << "no reset";
  const double back_level = target_mean(now);
  EXPECT_LT(back_level, 0.5 * front_level) << "front " << front_level << ", back " << back_level;
  RecordProperty("front_lit_mean", std::to_string(front_level));
  RecordProperty("back_lit_mean", std::to_string(back_level));
  EXPECT_NEAR(snapshot_of(session).sky.sun_direction_I.z(), -1, 1e-12) << "light travelling towards the camera";
  session.step();
  EXPECT_NEAR(target_mean(session.environment().last()), back_level, 0.05 * front_level);
  // The next reset starts the episode as a session that had the new sun all along.
  UiEffects reset;
  model.apply(ui::ResetEpisode{}, reset);
  for (const SimCommand& c : reset.sim) session.apply(c);
  SimSession fresh(back, "manual", 1);
  EXPECT_EQ(cv::norm(cv_view(session.environment().last().observation.rgb),
                     cv_view(fresh.environment().last().observation.rgb), cv::NORM_INF),
            0);
}

TEST(SimSession, ALiveEditOfMoreThanTheSkyIsRefusedAndCounted) {
  SimSession session(box_scene(), "manual", 1);
  SceneSpec camera = box_scene();
  camera.camera.fov_x_deg = 50;
  session.apply(sim::ChangeSky{camera});
  const SimSnapshot s = snapshot_of(session);
  EXPECT_EQ(s.scene_refusals, 1u);
  EXPECT_TRUE(s.message.error);
  EXPECT_NE(s.message.text.find("not a live edit"), std::string::npos) << s.message.text;
}

}  // namespace
}  // namespace avt
