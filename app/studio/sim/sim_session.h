#pragma once
// The simulation side of the studio without its thread: environment, agent, pacing state,
// episode history and session statistics, driven by SimCommands. SimThread runs it on its
// own thread; tests drive it directly. Everything here must stay on the thread that built it,
// because the environment's OSMesa context is current there.
#include <cstdint>
#include <map>
#include <memory>
#include <string>

#include "agents/agent.h"
#include "app/studio/model/orbit_camera.h"
#include "app/common/action_statistics.h"
#include "app/studio/sim/episode_history.h"
#include "app/studio/sim/q_history.h"
#include "app/studio/sim/session_stats.h"
#include "app/studio/sim/sim_command.h"
#include "app/studio/sim/sim_snapshot.h"
#include "app/studio/sim/step_pacer.h"
#include "engine/env/environment.h"
#include "engine/env/observer_camera.h"
#include "engine/io/video_writer.h"

namespace avt {

class SimSession {
 public:
  // Builds the world and the agent and resets to `seed`. Throws InputError when the engine
  // refuses the scene (e.g. a missing mesh) or the registry the agent spec.
  SimSession(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed);
  ~SimSession();

  // Applies one command. Refused input (InputError) becomes the snapshot's error message.
  void apply(const SimCommand& command);
  // One control step: the agent decides, the environment steps. After an episode ends, the
  // next call starts a new one with the next seed.
  void step();
  // Stops playing and shows `text` as an error (a failure while stepping).
  void pause_with_error(const std::string& text);

  bool playing() const { return playing_; }
  bool as_fast_as_possible() const { return as_fast_as_possible_; }
  StepPacer& pacer() { return pacer_; }
  std::uint64_t commands_applied() const { return commands_applied_; }
  const Environment& environment() const { return *env_; }
  const Agent& agent() const { return *agent_; }
  const SessionStats& stats() const { return stats_; }

  // Renders the observer view and copies everything the UI shows into `out`.
  void fill(SimSnapshot& out, double steps_per_s);

 private:
  void on(const sim::Play& c);
  void on(const sim::Step& c);
  void on(const sim::Reset& c);
  void on(const sim::ChangeSky& c);
  void on(const sim::Speed& c);
  void on(const sim::SwitchAgent& c);
  void on(const sim::TeleopKey& c);
  void on(const sim::TeleopButton& c);
  void on(const sim::ReleaseTeleop& c);
  void on(const sim::Observer& c);
  void on(const sim::CameraVideo& c);
  void on(const sim::ExportTrajectory& c);
  void on(const sim::PlaceTarget& c);
  void on(const sim::PushTarget& c);

  void rebuild(const SceneSpec& scene);
  void start_episode(std::uint64_t seed);
  void record(const StepResult& result, int action);
  void post(bool error, std::string text);
  void fill_sky(SkyView& sky) const;
  ManualAgent* manual_agent();

  std::unique_ptr<Environment> env_;
  std::unique_ptr<ObserverCamera> observer_;  // the observer view, on env_'s world
  std::unique_ptr<Agent> agent_;
  std::string agent_spec_;
  std::uint64_t reset_seed_ = 0;    // seed of the last Reset; episode k of the run uses stream_seed(reset_seed_, k)
  std::uint64_t seed_ = 0;          // this episode's seed
  int episodes_since_reset_ = 0;
  bool ended_ = false;              // the last step ended the episode
  double episode_return_ = 0;
  int last_action_ = -1;
  bool playing_ = false;
  double speed_ = 1.0;              // unitless
  bool as_fast_as_possible_ = false;
  StepPacer pacer_;
  OrbitCamera orbit_;
  EpisodeHistory history_;
  QHistory q_history_;
  std::vector<Eigen::Vector3d> push_I_N_;  // N in I per target, applied on every step while held
  ActionStatistics episode_actions_;                        // this episode, whichever agent chose
  std::map<std::string, ActionStatistics> session_actions_; // since the session began, per agent spec
  SessionStats stats_;
  std::unique_ptr<VideoWriter> camera_video_;
  Image8u3 camera_bgr_;             // staging frame for the camera video, BGR
  SimMessage message_;
  std::uint64_t commands_applied_ = 0;
  std::uint64_t scene_refusals_ = 0;  // Reset and ChangeSky scenes the engine refused
};

}  // namespace avt
