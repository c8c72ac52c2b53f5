#pragma once
// What the UI asks of the simulation thread. Commands are queued and applied in order
// between steps; the simulation never waits for the UI to send them.
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>

#include "agents/manual/manual_agent.h"
#include "app/studio/model/orbit_camera.h"
#include "engine/scene/scene_spec.h"

namespace avt::sim {

struct Play {
  bool playing = false;
};
// One control step, when paused.
struct Step {};
// A new episode; with `scene`, the environment is rebuilt from it first.
struct Reset {
  std::optional<SceneSpec> scene;
  std::uint64_t seed = 0;
};
// The running episode under the sky of `scene` (its lighting, sensors and randomisation;
// everything else as running): the studio's live lighting edits (Environment::change_sky).
struct ChangeSky {
  SceneSpec scene;
};
struct Speed {
  double factor = 1.0;              // unitless, simulated time per wall time
  bool as_fast_as_possible = false;
};
// Switches the agent live (registry spec: "manual", "pbvs:kcf", "dqn:FILE", ...).
struct SwitchAgent {
  std::string spec;
};
// Teleoperation, forwarded to the manual agent (ignored by other agents).
struct TeleopKey {
  ManualKey key = ManualKey::W;
  bool down = false;
};
struct TeleopButton {
  int action = 0;  // 0..10, 0 = released
};
struct ReleaseTeleop {};
struct Observer {
  OrbitCamera orbit;
};
// Start (with a path) or stop (without) recording the chaser camera, one frame per step.
struct CameraVideo {
  std::optional<std::filesystem::path> path;
};
// Writes the current episode's trajectory CSV (app/common/trajectory_log.h).
struct ExportTrajectory {
  std::filesystem::path path;
};
// Sets target `index` at p_C_T in the current camera frame (Environment::place_target),
// keeping its attitude: the Study panel's click on a Q-map cell, a drag in the observer.
struct PlaceTarget {
  int index = 0;
  Eigen::Vector3d p_C_T_m = Eigen::Vector3d(0, 0, 5);  // m
};

// Pushes target `index` with a force on every step from now on (Environment::push_target),
// until a push of zero: the observer's Ctrl+drag, as MuJoCo's simulate perturbs a body.
struct PushTarget {
  int index = 0;
  Eigen::Vector3d force_I_N = Eigen::Vector3d::Zero();  // N in I
};

}  // namespace avt::sim

namespace avt {

using SimCommand = std::variant<sim::Play, sim::Step, sim::Reset, sim::ChangeSky, sim::Speed, sim::SwitchAgent, sim::TeleopKey,
                                sim::TeleopButton, sim::ReleaseTeleop, sim::Observer, sim::CameraVideo,
                                sim::ExportTrajectory, sim::PlaceTarget, sim::PushTarget>;

}  // namespace avt
