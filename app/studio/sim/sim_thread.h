#pragma once
// The simulation on its own thread: it builds a SimSession there (so the environment's OSMesa
// context lives and is used only there), applies queued commands, steps in real time at the
// chosen speed (or as fast as possible) and publishes snapshots. It never waits for the UI;
// the UI never waits for it.
#include <atomic>
#include <cstdint>
#include <future>
#include <string>
#include <thread>

#include "app/studio/sim/command_queue.h"
#include "app/studio/sim/latest_value.h"
#include "app/studio/sim/sim_command.h"
#include "app/studio/sim/sim_snapshot.h"
#include "engine/scene/scene_spec.h"

namespace avt {

class SimThread {
 public:
  // Starts the thread and waits only for the first world to be built; rethrows its error
  // here (InputError for a scene or agent the engine refuses).
  SimThread(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed);
  ~SimThread();  // stops and joins the thread
  SimThread(const SimThread&) = delete;
  SimThread& operator=(const SimThread&) = delete;

  void send(SimCommand command);
  // Commands sent so far; a snapshot with commands_applied equal to this has seen them all.
  std::uint64_t commands_sent() const { return commands_sent_; }
  // Swaps the newest snapshot into `front`; false (and `front` untouched) if none is new.
  bool take_latest(SimSnapshot& front) { return snapshots_.take(front); }

 private:
  void run(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed,
           std::promise<void>& started);

  CommandQueue<SimCommand> commands_;
  LatestValue<SimSnapshot> snapshots_;
  std::uint64_t commands_sent_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace avt
