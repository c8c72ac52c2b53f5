#include "app/studio/sim/sim_thread.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "app/studio/rate_meter.h"
#include "app/studio/sim/sim_session.h"
#include "app/studio/sim/thread_priority.h"

namespace avt {

namespace {
constexpr double kPublishPeriodS = 1.0 / 60;  // s; no UI shows more snapshots than this
constexpr double kHeartbeatS = 0.25;          // s; steps/s and clocks stay fresh when idle
constexpr double kIdleWaitS = 0.05;           // s; longest sleep when nothing is owed
}  // namespace

SimThread::SimThread(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed) {
  std::promise<void> started;
  std::future<void> ready = started.get_future();
  // The thread owns the promise, so nothing it touches lives on this stack frame.
  thread_ = std::thread([this, scene, agent_spec, seed, started = std::move(started)]() mutable {
    run(scene, agent_spec, seed, started);
  });
  // The first world must exist before the UI starts: a refused scene is reported here.
  try {
    ready.get();
  } catch (...) {
    thread_.join();
    throw;
  }
}

SimThread::~SimThread() {
  stop_ = true;
  commands_.wake();
  thread_.join();
}

void SimThread::send(SimCommand command) {
  ++commands_sent_;
  commands_.push(std::move(command));
}

void SimThread::run(const SceneSpec& scene, const std::string& agent_spec, std::uint64_t seed,
                    std::promise<void>& started) {
  // The UI keeps the upper hand on a busy machine; threads llvmpipe starts for this thread's
  // context inherit the lower priority.
  lower_thread_priority();
  // The session (and its OSMesa context) is built here and never leaves this thread.
  std::unique_ptr<SimSession> session;
  try {
    session = std::make_unique<SimSession>(scene, agent_spec, seed);
  } catch (...) {
    started.set_exception(std::current_exception());
    return;
  }
  started.set_value();

  using Clock = std::chrono::steady_clock;
  const Clock::time_point t0 = Clock::now();
  const auto now_s = [t0] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  RateMeter steps_rate;
  SimSnapshot back;
  std::vector<SimCommand> batch;
  double last_s = now_s();
  double published_s = -1;
  bool dirty = true;
  while (!stop_) {
    // Commands first, so a pause or a reset takes effect before the next step.
    commands_.drain(batch);
    for (const SimCommand& command : batch) session->apply(command);
    const double now = now_s();
    const double dt = now - last_s;
    last_s = now;

    // Steps owed by real-time pacing, or as many as fit in one publication period.
    try {
      if (session->playing() && session->as_fast_as_possible()) {
        const double until = now + kPublishPeriodS;
        while (session->playing() && now_s() < until && commands_.empty() && !stop_) {
          session->step();
          steps_rate.tick(now_s());
        }
        dirty = true;
      } else if (session->playing()) {
        for (int n = session->pacer().due(dt); n > 0; --n) {
          session->step();
          steps_rate.tick(now_s());
          dirty = true;
        }
      }
    } catch (const std::exception& e) {
      session->pause_with_error(std::string("runtime error: ") + e.what());
      dirty = true;
    }

    // Publish at once after commands (the UI may be waiting to see them), else at most
    // every publication period, and at least every heartbeat.
    const double t = now_s();
    const bool answer_commands = !batch.empty();
    if (answer_commands || (dirty && t - published_s >= kPublishPeriodS) || t - published_s >= kHeartbeatS) {
      session->fill(back, steps_rate.rate(t));
      snapshots_.publish(back);
      published_s = t;
      dirty = false;
    }

    // Sleep until a step or a publication is due, or a command arrives.
    if (session->playing() && session->as_fast_as_possible()) continue;
    double wait = dirty ? kPublishPeriodS - (t - published_s) : kIdleWaitS;
    if (session->playing()) wait = std::min(wait, session->pacer().wait_s());
    commands_.wait_for(std::chrono::duration<double>(std::max(0.0, wait)));
  }
}

}  // namespace avt
