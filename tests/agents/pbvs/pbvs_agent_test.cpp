#include "agents/pbvs/pbvs_agent.h"

#include <gtest/gtest.h>

#include <chrono>
#include <opencv2/imgproc.hpp>

#include "engine/env/action_set.h"
#include "tests/agents/agent_loop.h"
#include "tests/agents/library_scene.h"

namespace avt {
namespace {

// How a PBVS agent did over a run: tracker health and estimate error against the truth.
struct TrackingRecord {
  int steps = 0;                 // steps run
  int tracked_steps = 0;         // steps with tracker_ok and an estimate
  double worst_error_m = 0;      // m, largest |estimate - true p_C_T| while tracked
  double act_seconds = 0;        // s, wall time spent inside act()
};

// Runs `agent` on `scene` for `steps` steps, comparing each estimate with the frame's truth.
TrackingRecord track(const SceneSpec& scene, PbvsAgent& agent, int steps) {
  Environment env(scene);
  TrackingRecord record;
  // Times act() alone: the agent's decisions per second, apart from the simulator's.
  struct TimedAgent : Agent {
    PbvsAgent& inner;
    double& seconds;
    TimedAgent(PbvsAgent& a, double& s) : inner(a), seconds(s) {}
    std::string name() const override { return inner.name(); }
    void reset(const AgentContext& c) override { inner.reset(c); }
    ChaserCommand act(const Observation& o) override {
      const auto start = std::chrono::steady_clock::now();
      const ChaserCommand command = inner.act(o);
      seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      return command;
    }
  } timed(agent, record.act_seconds);
  record.steps = testing::run_agent(env, timed, 0, steps, [&](const Agent&, const Eigen::Vector3d& p_C_T_seen, const StepResult&) {
    const AgentTelemetry& t = agent.telemetry();
    if (t.tracker_ok && t.has_estimate) {
      ++record.tracked_steps;
      record.worst_error_m = std::max(record.worst_error_m, (t.p_C_T_estimate - p_C_T_seen).norm());
      if (getenv("AVT_DEBUG")) std::cout << "DBG " << (t.p_C_T_estimate - p_C_T_seen).transpose() << " | " << p_C_T_seen.transpose() << " box " << t.box << "\n";
    }
    return true;
  });
  return record;
}

// A slowly drifting, slowly spinning target starting off r*.
SceneSpec slow_scene(SceneSpec scene) {
  scene.targets[0].initial.v_C_T_mps = {0.05, -0.03, 0.04};
  return scene;
}

TEST(PbvsAgent, KcfFollowsTheBoxTargetAndEstimatesItsPosition) {
  PbvsAgent agent(TrackerKind::Kcf);
  const TrackingRecord r = track(slow_scene(testing::box_scene({0.4, -0.3, 6.5}, {10, 20, 0}, {1, 2, 1})), agent, 100);
  std::cout << "box: tracked " << r.tracked_steps << "/" << r.steps << ", worst error " << r.worst_error_m << " m\n";
  EXPECT_EQ(r.tracked_steps, 100);
  EXPECT_LT(r.worst_error_m, 0.3);
}

TEST(PbvsAgent, KcfFollowsALibraryTargetWithinThirtyCentimetres) {
  if (!testing::library_available()) GTEST_SKIP() << "assets/targets/manifest.json not generated yet";
  for (const char* model : {"satellite_01", "capsule_01"}) {
    PbvsAgent agent(TrackerKind::Kcf);
    const TrackingRecord r =
        track(slow_scene(testing::library_scene(model, {0.4, -0.3, 6.5}, {10, 20, 0}, {1, 2, 1})), agent, 100);
    std::cout << model << ": tracked " << r.tracked_steps << "/" << r.steps << ", worst error " << r.worst_error_m
              << " m, " << r.steps / r.act_seconds << " decisions/s\n";
    EXPECT_EQ(r.tracked_steps, 100) << model;
    EXPECT_LT(r.worst_error_m, 0.3) << model;
  }
}

TEST(PbvsAgent, EveryTrackerKindFollowsTheBox) {
  for (TrackerKind kind : {TrackerKind::Kcf, TrackerKind::Csrt, TrackerKind::Mosse, TrackerKind::Mil}) {
    PbvsAgent agent(kind);
    const TrackingRecord r = track(slow_scene(testing::box_scene({0.4, -0.3, 6.5})), agent, 30);
    std::cout << agent.name() << ": tracked " << r.tracked_steps << "/" << r.steps << ", worst error "
              << r.worst_error_m << " m, " << r.steps / r.act_seconds << " decisions/s\n";
    EXPECT_EQ(r.tracked_steps, 30) << agent.name();
    EXPECT_LT(r.worst_error_m, 0.3) << agent.name();
  }
}

TEST(PbvsAgent, HoldsWithoutReinitialisingOnceTheTrackerFails) {
  // Synthetic frames: a textured target, then an empty sky (KCF loses it), then the target again.
  const Intrinsics k = Intrinsics::from_camera(CameraSpec{});
  cv::Mat rgb(k.height_px, k.width_px, CV_8UC3, cv::Scalar(0, 0, 0));
  cv::Mat depth_m(k.height_px, k.width_px, CV_32FC1, cv::Scalar(0));
  const cv::Rect target(100, 90, 60, 50);
  cv::randu(rgb(target), cv::Scalar(0, 0, 0), cv::Scalar(255, 255, 255));
  depth_m(target).setTo(7.0);
  const cv::Mat empty_rgb = cv::Mat::zeros(rgb.size(), rgb.type());
  const cv::Mat empty_depth = cv::Mat::zeros(depth_m.size(), depth_m.type());

  PbvsAgent agent(TrackerKind::Kcf);
  AgentContext context;
  context.intrinsics = k;
  agent.reset(context);
  Observation seen{rgb, depth_m, 0, 0};
  const ChaserCommand first = agent.act(seen);
  EXPECT_TRUE(agent.telemetry().tracker_ok);
  EXPECT_GT(first.u_B.z(), 0);  // 7 m away: close in
  Observation sky{empty_rgb, empty_depth, 1, 0.1};
  agent.act(sky);
  ASSERT_FALSE(agent.telemetry().tracker_ok);
  for (int step = 2; step < 6; ++step) {
    const ChaserCommand command = agent.act(Observation{rgb, depth_m, step, step * 0.1});
    EXPECT_FALSE(agent.telemetry().tracker_ok);
    EXPECT_FALSE(agent.telemetry().has_estimate);
    EXPECT_EQ(command.action, 0);
    EXPECT_EQ(command.u_B, Eigen::Vector3d::Zero());
  }
  // A new episode starts over from the depth box.
  agent.reset(context);
  agent.act(seen);
  EXPECT_TRUE(agent.telemetry().tracker_ok);
}

TEST(PbvsAgent, KcfDecisionRateOn256x256) {
  // act() alone over 300 steps; printed for the benchmark table, asserted only loosely.
  SceneSpec scene = testing::library_available() ? testing::library_scene("satellite_01", {0.4, -0.3, 6.5})
                                                 : testing::box_scene({0.4, -0.3, 6.5});
  PbvsAgent agent(TrackerKind::Kcf);
  const TrackingRecord r = track(slow_scene(scene), agent, 300);
  const double rate = r.steps / r.act_seconds;
  std::cout << "pbvs-kcf on " << (scene.targets[0].model.empty() ? "box" : scene.targets[0].model) << ": " << rate
            << " decisions/s over " << r.steps << " steps\n";
  RecordProperty("decisions_per_second", std::to_string(rate));
  EXPECT_EQ(r.steps, 300);
  EXPECT_GT(rate, 20);
}

}  // namespace
}  // namespace avt
