#include "agents/pbvs/pbvs_agent.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "agents/agent_loop.h"
#include "agents/pbvs/frustum_average.h"
#include "engine/env/pointing_law.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/library_scene.h"
#include "engine/image/cv_image.h"

namespace avt {
namespace {

// How a PBVS agent did over a run.
struct TrackingRecord {
  int steps = 0;                // steps run
  int tracked_steps = 0;        // steps with tracker_ok and an estimate
  double worst_vs_ideal_m = 0;  // m, largest |estimate - Eq. 11 on the true mask's box|
  double worst_lateral_m = 0;   // m, largest |x, y of estimate - true p_C_T|
  double worst_vs_truth_m = 0;  // m, largest |estimate - true p_C_T|
  double act_seconds = 0;       // s, wall time spent inside the agent's act()
};

// Wraps the agent under test for the harness: the wrapper takes the ground truth (the wrapped
// PBVS agent never sees it), times act() and scores the estimate against the truth and against
// the ideal frustum average, the one a perfect 2-D box would give. The ideal one separates the
// tracker's error from the bias of Eq. 11 itself (it averages the visible surface, which lies
// in front of the centre of mass).
class ProbedAgent : public Agent {
 public:
  ProbedAgent(PbvsAgent& inner, TrackingRecord& record) : inner_(inner), record_(record) {}
  std::string name() const override { return inner_.name(); }
  void reset(const AgentContext& context) override {
    intrinsics_ = context.intrinsics;
    inner_.reset(context);
  }
  bool needs_ground_truth() const override { return true; }
  void observe_ground_truth(const StepInfo& info) override {
    p_C_T_true_ = info.p_C_T_m;
    true_box_ = to_cv(info.bbox);
  }
  ChaserCommand act(const Observation& observation) override {
    const auto start = std::chrono::steady_clock::now();
    const ChaserCommand command = inner_.act(observation);
    record_.act_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++record_.steps;
    const AgentTelemetry& t = inner_.telemetry();
    const auto ideal = frustum_average(cv_view(observation.depth_m), true_box_, intrinsics_);
    if (t.tracker_ok && t.has_estimate && ideal) {
      ++record_.tracked_steps;
      const Eigen::Vector3d error = t.p_C_T_estimate - p_C_T_true_;
      record_.worst_vs_ideal_m = std::max(record_.worst_vs_ideal_m, (t.p_C_T_estimate - *ideal).norm());
      record_.worst_lateral_m = std::max(record_.worst_lateral_m, error.head<2>().norm());
      record_.worst_vs_truth_m = std::max(record_.worst_vs_truth_m, error.norm());
    }
    return command;
  }

 private:
  PbvsAgent& inner_;
  TrackingRecord& record_;
  Intrinsics intrinsics_;
  Eigen::Vector3d p_C_T_true_ = Eigen::Vector3d::Zero();
  cv::Rect true_box_;
};

TrackingRecord track(const SceneSpec& scene, PbvsAgent& agent, int steps) {
  Environment env(scene);
  TrackingRecord record;
  ProbedAgent probe(agent, record);
  testing::run_agent(env, probe, 0, steps, [](const StepResult&) { return true; });
  std::cout << agent.name() << " on " << (scene.targets[0].model.empty() ? "box" : scene.targets[0].model)
            << ": tracked " << record.tracked_steps << "/" << record.steps << ", worst error vs ideal Eq. 11 "
            << record.worst_vs_ideal_m << " m, lateral " << record.worst_lateral_m << " m, vs truth "
            << record.worst_vs_truth_m << " m, " << record.steps / record.act_seconds << " decisions/s\n";
  return record;
}

// Slow motion: a target drifting at (0.05, -0.03, 0.04) m/s and spinning at (1, 2, 1) deg/s,
// starting off r* so the chaser moves too.
SceneSpec slow_motion(SceneSpec scene) {
  scene.targets[0].initial.v_C_T_mps = {0.05, -0.03, 0.04};
  return scene;
}
const Eigen::Vector3d kStart_m(0.4, -0.3, 6.5);
const Eigen::Vector3d kAttitude_deg(10, 20, 0);
const Eigen::Vector3d kSpin_degps(1, 2, 1);

TEST(PbvsAgent, KcfFollowsTheBoxTarget) {
  PbvsAgent agent(TrackerKind::Kcf);
  const TrackingRecord r = track(slow_motion(testing::box_scene(kStart_m, kAttitude_deg, kSpin_degps)), agent, 100);
  EXPECT_EQ(r.tracked_steps, 100);
  EXPECT_LT(r.worst_vs_ideal_m, 0.3);
  EXPECT_LT(r.worst_lateral_m, 0.3);
  EXPECT_LT(r.worst_vs_truth_m, 0.5);  // the near face is 0.25 m in front of the centre
}

TEST(PbvsAgent, KcfFollowsLibraryTargetsWithinThirtyCentimetres) {
  if (!testing::library_available()) GTEST_SKIP() << "assets/targets/manifest.json not generated yet";
  // Training targets only (the eval ones are held out).
  for (const char* model : {"satellite_01", "capsule_01"}) {
    PbvsAgent agent(TrackerKind::Kcf);
    const TrackingRecord r =
        track(slow_motion(testing::library_scene(model, kStart_m, kAttitude_deg, kSpin_degps)), agent, 100);
    EXPECT_EQ(r.tracked_steps, 100) << model;
    EXPECT_LT(r.worst_vs_ideal_m, 0.3) << model;
    // Eq. 11 averages the visible surface, not the centre of mass: depth comes out short by up to
    // about half the target's depth (0.3-0.45 m here) and an asymmetric shape shifts x, y a little.
    EXPECT_LT(r.worst_vs_truth_m, 0.6) << model;
  }
}

TEST(PbvsAgent, EveryTrackerKindFollowsATexturedTarget) {
  // MOSSE needs texture (it loses the plain grey box at once), so a library target if there is one.
  const bool library = testing::library_available();
  const SceneSpec scene = library ? testing::library_scene("satellite_01", kStart_m, kAttitude_deg, kSpin_degps)
                                  : testing::box_scene(kStart_m, kAttitude_deg, kSpin_degps);
  for (TrackerKind kind : {TrackerKind::Kcf, TrackerKind::Csrt, TrackerKind::Mosse, TrackerKind::Mil}) {
    if (!library && kind == TrackerKind::Mosse) continue;
    PbvsAgent agent(kind);
    const TrackingRecord r = track(slow_motion(scene), agent, 30);
    EXPECT_EQ(r.tracked_steps, 30) << agent.name();
    EXPECT_LT(r.worst_vs_ideal_m, 0.3) << agent.name();
  }
}

TEST(PbvsAgent, HoldsWithoutReinitialisingOnceTheTrackerFails) {
  // Synthetic frames: a textured target, then an empty sky (MOSSE, whose peak-to-sidelobe test is
  // strict, reports the loss; KCF keeps answering), then the target again.
  const Intrinsics k = Intrinsics::from_camera(CameraSpec{});
  cv::Mat rgb(k.height_px, k.width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  const cv::Rect target(100, 90, 60, 50);
  cv::randu(rgb(target), cv::Scalar::all(0), cv::Scalar::all(255));
  depth_m(target).setTo(7.0);
  const cv::Mat sky_rgb = cv::Mat::zeros(rgb.size(), rgb.type());
  const auto observation = [&](const cv::Mat& colour, int step) {
    return Observation{image_from_cv<Image8u3>(colour), image_from_cv<Image32f1>(depth_m), step, step * 0.1};
  };

  PbvsAgent agent(TrackerKind::Mosse);
  AgentContext context;
  context.intrinsics = k;
  agent.reset(context);
  const ChaserCommand first = agent.act(observation(rgb, 0));
  EXPECT_TRUE(agent.telemetry().tracker_ok);
  EXPECT_GT(first.u_B.z(), 0);  // 7 m away: close in
  agent.act(observation(sky_rgb, 1));
  ASSERT_FALSE(agent.telemetry().tracker_ok);
  for (int step = 2; step < 6; ++step) {
    const ChaserCommand command = agent.act(observation(rgb, step));
    EXPECT_FALSE(agent.telemetry().tracker_ok);
    EXPECT_FALSE(agent.telemetry().has_estimate);
    EXPECT_EQ(command.action, 0);
    EXPECT_EQ(command.u_B, Eigen::Vector3d::Zero());
  }
  // A new episode starts over from the depth box.
  agent.reset(context);
  agent.act(observation(rgb, 0));
  EXPECT_TRUE(agent.telemetry().tracker_ok);
}

// A controlled chaser: PBVS's first turn is the pointing law on its box (towards the target,
// about as far as the target is off the axis), and over a laterally drifting episode it keeps
// the target nearer the optical axis than the fixed chaser does.
TEST(PbvsAgent, ControlledChaserPointsAtItsBox) {
  SceneSpec scene = testing::box_scene({0.8, 0.4, 5.0});
  scene.targets[0].initial.v_C_T_mps = {0.1, 0, 0};
  scene.episode.max_steps = 150;
  scene.chaser.attitude = AttitudeMode::Controlled;
  {
    Environment env(scene);
    PbvsAgent agent(TrackerKind::Kcf);
    const StepResult& first = begin_episode(env, agent, 0);
    const double true_error_rad = first.info.pointing_error_deg * M_PI / 180;  // C++17 here (clang builds these tests so)
    const ChaserCommand command = agent.act(first.observation);
    EXPECT_LT(command.turn_C_rad.x(), 0);  // the target is below the centre: pitch down (-x)
    EXPECT_GT(command.turn_C_rad.y(), 0);  // and right of it: yaw right (+y)
    EXPECT_NEAR(command.turn_C_rad.norm(), true_error_rad, 0.25 * true_error_rad);
    EXPECT_EQ(command.turn_C_rad.z(), 0);
  }
  const auto mean_pointing_deg = [&](AttitudeMode mode) {
    scene.chaser.attitude = mode;
    Environment env(scene);
    PbvsAgent agent(TrackerKind::Kcf);
    const EpisodeStats stats = run_episode(env, agent, 0, 150);
    EXPECT_EQ(stats.length, 150);
    EXPECT_LT(env.last().info.error_m, 1.0);
    return stats.pointing_error_deg;
  };
  const double fixed_deg = mean_pointing_deg(AttitudeMode::Fixed), controlled_deg = mean_pointing_deg(AttitudeMode::Controlled);
  std::cout << "mean pointing error: fixed " << fixed_deg << " deg, controlled " << controlled_deg << " deg\n";
  EXPECT_LT(controlled_deg, fixed_deg);
}

// 300 steps at 256x256 without losing the target. Its rate is `avt bench --agents pbvs:kcf`'s
// business, not a test's: the figure is recorded only.
TEST(PbvsAgent, KcfTracksASlowTargetFor300Steps) {
  const SceneSpec scene =
      testing::library_available() ? testing::library_scene("satellite_01", kStart_m) : testing::box_scene(kStart_m);
  PbvsAgent agent(TrackerKind::Kcf);
  const TrackingRecord r = track(slow_motion(scene), agent, 300);
  RecordProperty("decisions_per_second", std::to_string(r.steps / r.act_seconds));
  EXPECT_EQ(r.steps, 300);
}

}  // namespace
}  // namespace avt
