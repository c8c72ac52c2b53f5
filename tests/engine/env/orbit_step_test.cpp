// The orbit block through the real engine step, physics only (no render per step): a free
// target under HCW and two-body dynamics against closed-form answers (docs/orbit.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <opencv2/core/utility.hpp>

#include "engine/env/step.h"
#include "engine/env/action_set.h"
#include "engine/env/vector_env.h"
#include "engine/io/input_error.h"
#include "engine/orbit/earth.h"
#include "engine/orbit/hcw.h"
#include "engine/orbit/propellant.h"
#include "engine/orbit/relative_dynamics.h"
#include "engine/scene/scene_json.h"
#include "tests/engine/physics_run.h"
#include "tests/engine/test_scenes.h"

namespace avt {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// The box target, free (no push, chaser idle), under `model` about a 500 km orbit.
SceneSpec orbit_scene(OrbitModel model, Eigen::Vector3d p_C_T, Eigen::Vector3d v_C_T, double period_s, int substeps) {
  SceneSpec scene = testing::box_scene(p_C_T);
  scene.targets[0].initial.v_C_T_mps = v_C_T;
  scene.orbit.model = model;
  scene.episode.control_period_s = period_s;
  scene.episode.substeps = substeps;
  return scene;
}

using testing::PhysicsRun;

// The closed-form HCW state after t of a body that starts at p_I, v_I (I of the scene).
RelativeState hcw_expected_I(const OrbitSpec& orbit, const Eigen::Vector3d& p_I, const Eigen::Vector3d& v_I, double t) {
  const Eigen::Matrix3d R = R_L_I(orbit.boresight);
  const RelativeState end = hcw_propagate({R * p_I, R * v_I}, reference_mean_motion(orbit), t);
  return {R.transpose() * end.p_L_m, R.transpose() * end.v_L_mps};
}

double orbit_period_s(const OrbitSpec& orbit) { return 2 * std::numbers::pi / reference_mean_motion(orbit); }

TEST(OrbitStep, HcwTargetMatchesTheClosedFormAfterOneOrbit) {
  for (const Boresight boresight : {Boresight::VBar, Boresight::RBar}) {
    SceneSpec scene = orbit_scene(OrbitModel::Hcw, {1.0, -0.5, 8.0}, {0.004, -0.002, 0.003}, 1.0, 10);
    scene.orbit.boresight = boresight;
    PhysicsRun run(scene);
    const Eigen::Vector3d p0 = run.target().p_I_m, v0 = run.target().v_I_mps;
    const double period = orbit_period_s(scene.orbit);
    run.run(std::round(period));
    const RelativeState expected = hcw_expected_I(scene.orbit, p0, v0, std::round(period));
    // 1 mm per metre of initial offset (the bound); measured: below 1e-5 m.
    const double error_m = (run.target().p_I_m - expected.p_L_m).norm();
    std::printf("HCW one orbit (%s): %.3g m from the closed form, %.3g m off the straight line\n", to_string(boresight),
                error_m, (run.target().p_I_m - (p0 + v0 * std::round(period))).norm());
    EXPECT_LT(error_m, 1e-3 * p0.norm()) << to_string(boresight);
    EXPECT_LT((run.target().v_I_mps - expected.v_L_mps).norm(), 1e-6);
    // It really moved off the free straight line (by tens of metres: the drift of v_y).
    EXPECT_GT((run.target().p_I_m - (p0 + v0 * std::round(period))).norm(), 10.0);
    // The idle chaser sits at the LVLH origin, an equilibrium.
    EXPECT_LT(run.chaser().p_I_m.norm(), 1e-9);
  }
}

TEST(OrbitStep, EllipsePresetClosesAfterOnePeriod) {
  SceneSpec scene = orbit_scene(OrbitModel::Hcw, {0, 0, 5}, {0, 0, 0}, 0.5, 5);
  scene.targets[0].motion = MotionPreset::Ellipse;
  scene.targets[0].motion_size_m = 2.0;
  PhysicsRun run(scene);
  const Eigen::Vector3d p0 = run.target().p_I_m;
  const double n = reference_mean_motion(scene.orbit);
  // Starts 2 m above r* (y of I points to the Earth under the V-bar boresight), moving
  // backwards along-track at 2 n a.
  EXPECT_NEAR(p0.y(), -2.0, 1e-12);
  EXPECT_NEAR(run.target().v_I_mps.z(), -2 * n * 2.0, 1e-9);
  const double period = orbit_period_s(scene.orbit);
  const int half = static_cast<int>(period / 2 / 0.5), whole = static_cast<int>(period / 0.5);
  run.run(half * 0.5);
  // Half way round: 2 m below r*.
  EXPECT_NEAR(run.target().p_I_m.y(), 2.0, 1e-3);
  run.run((whole - half) * 0.5);
  // The last fraction of a step: a shorter advance through the same physics.
  run.scratch->physics.advance(Actuation{}, period - run.state.time_s, 0.1);
  std::printf("2:1 ellipse: closes within %.3g m after one period\n", (run.target().p_I_m - p0).norm());
  EXPECT_LT((run.target().p_I_m - p0).norm(), 0.01);
}

// A preset's target under hcw after t (whole steps of 1 s), in L.
struct PresetRun {
  RelativeState start_L, end_L;
};
PresetRun run_preset(MotionPreset preset, double size_m, double t_s, std::uint64_t seed = 1) {
  SceneSpec scene = orbit_scene(OrbitModel::Hcw, {0, 0, 5}, {0, 0, 0}, 1.0, 10);
  scene.targets[0].motion = preset;
  scene.targets[0].motion_size_m = size_m;
  PhysicsRun run(scene);
  if (seed != 1) reset_physics(*run.world, run.state, *run.scratch, seed);
  const Eigen::Matrix3d R = R_L_I(scene.orbit.boresight);
  PresetRun out;
  out.start_L = {R * run.target().p_I_m, R * run.target().v_I_mps};
  run.run(t_s);
  out.end_L = {R * run.target().p_I_m, R * run.target().v_I_mps};
  return out;
}

TEST(OrbitStep, OrbitalPresetsDoWhatTheirNamesSay) {
  const OrbitSpec orbit;
  const double n = reference_mean_motion(orbit), half = std::round(std::numbers::pi / n);
  // Along-track drift: the radial offset holds, the drift is -1.5 n x per second.
  const PresetRun drift = run_preset(MotionPreset::AlongTrack, -4.0, 1000);
  EXPECT_NEAR(drift.end_L.p_L_m.x(), -4.0, 1e-5);
  EXPECT_NEAR(drift.end_L.p_L_m.y() - drift.start_L.p_L_m.y(), 1.5 * n * 4.0 * 1000, 1e-4);
  // Radial hop: back on the V-bar after half an orbit, `size` closer along-track.
  const PresetRun hop = run_preset(MotionPreset::RadialHop, 3.0, half);
  EXPECT_NEAR(hop.start_L.p_L_m.x(), 0, 1e-12);
  EXPECT_NEAR(hop.end_L.p_L_m.x(), 0, 2e-3);
  EXPECT_NEAR(hop.start_L.p_L_m.y() - hop.end_L.p_L_m.y(), 3.0, 2e-3);
  // V-bar station: an equilibrium; R-bar station: drifts away radially (x'' = 3 n^2 x).
  const PresetRun vbar = run_preset(MotionPreset::VBarStation, 1.0, 600);
  EXPECT_NEAR((vbar.end_L.p_L_m - vbar.start_L.p_L_m).norm(), 0, 1e-6);
  EXPECT_NEAR(vbar.start_L.p_L_m.y(), 5.5, 1e-12);
  const PresetRun rbar = run_preset(MotionPreset::RBarStation, 1.0, 10);
  EXPECT_NEAR(rbar.start_L.p_L_m.x(), 5.5, 1e-12);
  EXPECT_NEAR(rbar.end_L.v_L_mps.x(), 3 * n * n * 5.5 * 10, 1e-3 * 3 * n * n * 5.5 * 10);
  // Random orbit: seeded, and closed after one period like every drawn ellipse.
  const double period = std::round(2 * std::numbers::pi / n);
  const PresetRun a = run_preset(MotionPreset::RandomOrbit, 2.0, period, 7);
  const PresetRun b = run_preset(MotionPreset::RandomOrbit, 2.0, 0, 7);
  const PresetRun c = run_preset(MotionPreset::RandomOrbit, 2.0, 0, 8);
  EXPECT_EQ(a.start_L.p_L_m, b.start_L.p_L_m);
  EXPECT_NE(a.start_L.p_L_m, c.start_L.p_L_m);
  EXPECT_NEAR(a.start_L.v_L_mps.y(), -2 * n * a.start_L.p_L_m.x(), 1e-9);  // Bullet holds floats
  // Closed up to the start's phase slip over the rounded period (|v| ~ 2 n a, 0.3 s).
  EXPECT_LT((a.end_L.p_L_m - a.start_L.p_L_m).norm(), 0.01);
}

TEST(OrbitStep, HcwAndTwoBodyAgreeForTenMetresOver100Seconds) {
  const Eigen::Vector3d p{3.0, -2.0, 9.0}, v{0.05, -0.03, 0.02};
  PhysicsRun hcw(orbit_scene(OrbitModel::Hcw, p, v, 0.1, 10));
  PhysicsRun two_body(orbit_scene(OrbitModel::TwoBody, p, v, 0.1, 10));
  PhysicsRun free(orbit_scene(OrbitModel::Free, p, v, 0.1, 10));
  hcw.run(100);
  two_body.run(100);
  free.run(100);
  // In double as well (Bullet's floats round both to the same bits at 10 m).
  const Eigen::Vector3d hcw_I = RelativeDynamics(hcw.world->scene().orbit).body_I(hcw.state.physics.orbit, 1).p_L_m;
  const Eigen::Vector3d two_body_I =
      RelativeDynamics(two_body.world->scene().orbit).body_I(two_body.state.physics.orbit, 1).p_L_m;
  std::printf("100 s: HCW vs two-body %.3g m (double: %.3g m), HCW vs free %.3g m\n",
              (hcw.target().p_I_m - two_body.target().p_I_m).norm(), (hcw_I - two_body_I).norm(),
              (hcw.target().p_I_m - free.target().p_I_m).norm());
  EXPECT_LT((hcw_I - two_body_I).norm(), 0.01);
  EXPECT_GT((hcw_I - two_body_I).norm(), 0.0);  // the models are not the same code
  EXPECT_LT((hcw.target().p_I_m - two_body.target().p_I_m).norm(), 0.01);
  // The orbital terms matter at this scale: the free target is far off both.
  EXPECT_GT((hcw.target().p_I_m - free.target().p_I_m).norm(), 0.1);
}

TEST(OrbitStep, TwoBodyReferenceConservesEnergyAndAngularMomentumOverAnOrbit) {
  SceneSpec scene = orbit_scene(OrbitModel::TwoBody, {0, 0, 5}, {0, 0, 0}, 1.0, 10);
  scene.orbit.eccentricity = 0.01;
  PhysicsRun run(scene);
  const OrbitState start = run.state.physics.orbit.reference;
  run.run(std::round(orbit_period_s(scene.orbit)));
  const OrbitState end = run.state.physics.orbit.reference;
  std::printf("two-body reference over one orbit: energy %.3g, angular momentum %.3g relative\n",
              std::abs(specific_energy(end) / specific_energy(start) - 1),
              (angular_momentum(end) - angular_momentum(start)).norm() / angular_momentum(start).norm());
  EXPECT_LT(std::abs(specific_energy(end) / specific_energy(start) - 1), 1e-9);
  EXPECT_LT((angular_momentum(end) - angular_momentum(start)).norm() / angular_momentum(start).norm(), 1e-9);
}

TEST(OrbitStep, J2RegressesTheReferenceNodeAtTheSecularRateThroughTheScene) {
  // The orbit block as a scene file gives it, stepped for whole orbits of about a day.
  nlohmann::json doc = scene_to_json(testing::box_scene());
  doc["orbit"] = {{"model", "two_body"}, {"j2", true}, {"altitude_km", 500}, {"inclination_deg", 51.6},
                  {"raan_deg", 10}, {"argument_of_latitude_deg", 0}};
  doc["episode"]["control_period_s"] = 10.0;
  doc["episode"]["substeps"] = 5;
  SceneSpec scene = scene_from_json(doc, "inline");
  scene.source_file = testing::testdata("inline.json");
  PhysicsRun run(scene);
  const double a = kEarthRadius_m + 500e3, n = mean_motion(a), i = 51.6 * kDegToRad;
  const double expected_radps = -1.5 * n * kEarthJ2 * std::pow(kEarthRadius_m / a, 2) * std::cos(i);
  const OrbitState start = run.state.physics.orbit.reference;
  EXPECT_NEAR(raan_of(start), 10 * kDegToRad, 1e-12);
  const double period = 2 * std::numbers::pi / n;
  const double span = std::floor(86400 / period) * period;
  run.run(std::floor(span / 10) * 10);
  const double t = run.state.time_s;
  const double drift = std::remainder(raan_of(run.state.physics.orbit.reference) - raan_of(start), 2 * std::numbers::pi) / t;
  std::printf("J2 node drift %.6g rad/s, secular formula %.6g rad/s\n", drift, expected_radps);
  EXPECT_NEAR(drift / expected_radps, 1.0, 0.02);
}

TEST(OrbitStep, ConstantForceSpendsFtOverMAndItsPropellant) {
  for (const OrbitModel model : {OrbitModel::Free, OrbitModel::Hcw, OrbitModel::TwoBody}) {
    SceneSpec scene = orbit_scene(model, {0, 0, 50}, {0, 0, 0}, 0.1, 10);
    PhysicsRun run(scene);
    ChaserCommand push;
    push.u_B = {0, 0, 20};  // N along z of B (along-track under the V-bar boresight)
    run.run(10.0, push);
    const double m = scene.chaser.mass_kg, expected = 20.0 * 10.0 / m;
    EXPECT_NEAR(run.state.delta_v_mps, expected, 1e-9 * expected) << to_string(model);
    const double propellant = propellant_kg(m, run.state.delta_v_mps, scene.chaser.isp_s);
    EXPECT_NEAR(propellant, m * (1 - std::exp(-expected / (220.0 * kStandardGravity_mps2))), 1e-6);
    // The push itself reaches the chaser whole (Bullet's velocity change, kept in double):
    // along-track speed F t / m, give or take the orbital terms (2 n v t ~ 2e-3 of it).
    EXPECT_NEAR(run.chaser().v_I_mps.z(), expected, 5e-3 * expected) << to_string(model);
  }
}

TEST(OrbitStep, AVelocityServoPaysForHoldingItsVelocityAgainstTheOrbit) {
  // Velocity mode, along-track at 0.1 m/s: the Coriolis term 2 n v pushes radially, and the
  // servo's velocity resets cancel it every substep, so delta-v grows at 2 n v (free: zero
  // after the first step's 0.1 m/s).
  SceneSpec scene = orbit_scene(OrbitModel::Hcw, {0, 0, 50}, {0, 0, 0}, 0.1, 10);
  scene.chaser.actuator = ActuatorMode::Velocity;
  PhysicsRun run(scene);
  ChaserCommand hold;
  hold.u_B = {0, 0, 0.1};  // m/s along z of B = along-track
  run.run(100.0, hold);
  const double n = reference_mean_motion(scene.orbit);
  const double orbital = run.state.delta_v_mps - 0.1;
  std::printf("velocity servo under HCW, 100 s: %.6g m/s beyond the first 0.1 m/s (2 n v t = %.6g)\n", orbital,
              2 * n * 0.1 * 100);
  EXPECT_NEAR(orbital, 2 * n * 0.1 * 100, 0.02 * 2 * n * 0.1 * 100);
}

TEST(OrbitStep, HcwForcedChaserMatchesADoublePrecisionIntegration) {
  // The finding: added through Bullet's float velocity, the HCW terms lose about 1 %.
  // Here Bullet contributes only the push; the rest is exact.
  SceneSpec scene = orbit_scene(OrbitModel::Hcw, {0, 0, 50}, {0, 0, 0}, 0.1, 10);
  PhysicsRun run(scene);
  ChaserCommand push;
  push.u_B = {5, -5, 10};
  run.run(200.0, push);
  // Reference: HCW plus the constant push, integrated by RK4 in L at 1 ms.
  const Eigen::Matrix3d R = R_L_I(scene.orbit.boresight);
  const double n = reference_mean_motion(scene.orbit);
  const Eigen::Vector3d a_L = R * push.u_B / scene.chaser.mass_kg;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  const auto f = [&](const Eigen::Vector3d& pp, const Eigen::Vector3d& vv) -> Eigen::Vector3d {
    return hcw_acceleration_L(pp, vv, n) + a_L;
  };
  const double h = 1e-3;
  for (int k = 0; k < 200000; ++k) {
    const Eigen::Vector3d k1v = f(p, v), k1p = v;
    const Eigen::Vector3d k2v = f(p + h / 2 * k1p, v + h / 2 * k1v), k2p = v + h / 2 * k1v;
    const Eigen::Vector3d k3v = f(p + h / 2 * k2p, v + h / 2 * k2v), k3p = v + h / 2 * k2v;
    const Eigen::Vector3d k4v = f(p + h * k3p, v + h * k3v), k4p = v + h * k3v;
    p += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  const Eigen::Vector3d v_I = R.transpose() * v, p_I = R.transpose() * p;
  // The orbital part of the velocity change (|v_HCW - F t / m|) is kept to well under 1 %.
  const Eigen::Vector3d orbital_part = v_I - push.u_B / scene.chaser.mass_kg * 200.0;
  EXPECT_GT(orbital_part.norm(), 0.05);
  std::printf("pushed chaser under HCW, 200 s: velocity %.3g m/s off (orbital part %.3g m/s), position %.3g m off\n",
              (run.chaser().v_I_mps - v_I).norm(), orbital_part.norm(), (run.chaser().p_I_m - p_I).norm());
  EXPECT_LT((run.chaser().v_I_mps - v_I).norm(), 1e-3 * orbital_part.norm());
  // Positions: the substep's semi-implicit Euler (Bullet's own scheme) costs h / t relative.
  EXPECT_LT((run.chaser().p_I_m - p_I).norm(), 1e-3 * p_I.norm());
}

TEST(OrbitStep, SnapshotContinuesBitForBitUnderHcwAndTwoBody) {
  for (const OrbitModel model : {OrbitModel::Hcw, OrbitModel::TwoBody}) {
    PhysicsRun run(orbit_scene(model, {0.5, 0.2, 6}, {0.02, 0.01, -0.03}, 0.1, 10));
    ChaserCommand push;
    push.u_B = {1, 2, -3};
    run.run(3.0, push);
    EpisodeState copy = run.state;
    run.run(3.0, push);
    StepScratch other(*run.world);
    for (int i = 0; i < 30; ++i) step_physics(*run.world, copy, other, push);
    EXPECT_EQ(copy.physics.targets[0].p_I_m, run.state.physics.targets[0].p_I_m) << to_string(model);
    EXPECT_EQ(copy.physics.chaser.v_I_mps, run.state.physics.chaser.v_I_mps);
    EXPECT_EQ(copy.delta_v_mps, run.state.delta_v_mps);
  }
}

TEST(OrbitStep, TheThreadCountChangesNothingUnderTwoBody) {
  SceneSpec scene = testing::random_box_scene();
  scene.orbit.model = OrbitModel::TwoBody;
  scene.orbit.j2 = true;
  scene.episode.max_steps = 6;  // autoresets within the run
  const int threads_before = cv::getNumThreads();
  // Every environment's double-precision bodies and delta-v after each step.
  const auto run = [&](int threads) {
    cv::setNumThreads(threads);
    VectorEnv vec(scene, 4);
    vec.reset(5);
    std::vector<double> bits;
    for (int step = 0; step < 10; ++step) {
      vec.step(std::vector<ChaserCommand>(4, command_from_action(step % 11, scene.chaser)));
      for (int i = 0; i < vec.size(); ++i) {
        const EpisodeState& s = vec.state(i);
        for (const OrbitState& body : s.physics.orbit.bodies_E)
          bits.insert(bits.end(), body.r_E_m.data(), body.r_E_m.data() + 3);
        bits.push_back(s.delta_v_mps);
      }
    }
    return bits;
  };
  const std::vector<double> one = run(1), two = run(2);
  cv::setNumThreads(threads_before);
  EXPECT_EQ(one, two);
}

TEST(OrbitStep, SceneWithoutOrbitBlockSavesWithoutOne) {
  SceneSpec scene = testing::box_scene();
  EXPECT_FALSE(scene_to_json(scene).contains("orbit"));
  scene.orbit.model = OrbitModel::Hcw;
  scene.orbit.altitude_km = 700;
  const SceneSpec back = scene_from_json(scene_to_json(scene), "inline");
  EXPECT_EQ(back.orbit.model, OrbitModel::Hcw);
  EXPECT_EQ(back.orbit.altitude_km, 700);
}

TEST(OrbitStep, HcwRefusesAnEccentricReference) {
  nlohmann::json doc = scene_to_json(testing::box_scene());
  doc["orbit"] = {{"model", "hcw"}, {"eccentricity", 0.1}};
  EXPECT_THROW(scene_from_json(doc, "inline"), InputError);
}

}  // namespace
}  // namespace avt
