#include "app/studio/study/study_worker.h"

#include "agents/agent_fit.h"
#include "agents/registry.h"
#include "app/studio/sim/thread_priority.h"
#include "engine/io/input_error.h"

namespace avt {

namespace {
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;
}  // namespace

StudyWorker::~StudyWorker() {
  cancel_ = true;
  if (thread_.joinable()) thread_.join();
}

bool StudyWorker::start(StudyJob job) {
  if (busy_) return false;
  if (thread_.joinable()) thread_.join();  // the last job's thread has finished its work
  cancel_ = false;
  done_ = 0;
  total_ = 0;
  what_ = std::holds_alternative<SpatialSweepJob>(job) ? "spatial Q map" : "motion study";
  started_ = std::chrono::steady_clock::now();
  busy_ = true;
  thread_ = std::thread([this, job = std::move(job)]() mutable { run(std::move(job)); });
  return true;
}

StudyProgressView StudyWorker::progress() const {
  StudyProgressView p;
  p.busy = busy_;
  if (!p.busy) return p;
  p.what = what_;
  p.done = done_;
  p.total = total_;
  p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (p.done > 0) p.left_s = p.elapsed_s / p.done * (p.total - p.done);
  return p;
}

std::optional<StudyOutcome> StudyWorker::take_finished() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(finished_, std::nullopt);
}

void StudyWorker::run(StudyJob job) {
  // Background work: behind the UI and the simulation, which must stay fluid.
  lower_thread_priority();
  StudyOutcome outcome = compute(job);
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = std::move(outcome);
  busy_ = false;
}

StudyOutcome StudyWorker::compute(const StudyJob& job) {
  StudyOutcome outcome;
  const StudyProgress progress = [this](int done, int total) {
    done_ = done;
    total_ = total;
    return !cancel_;
  };
  // A refused input or a failure becomes the outcome's message, as the CLI would print it.
  try {
    std::visit(Overloaded{
                   [&](const SpatialSweepJob& j) {
                     Environment env(spatial_qmap_scene(j.scene));
                     env.reset(j.seed);
                     std::unique_ptr<Agent> agent = make_agent(j.agent_spec);
                     require_agent_fits(*agent, env.world()->scene());
                     outcome.qmap = compute_spatial_qmap(env, *agent, j.agent_spec, j.request, j.q_C_T, j.seed, progress);
                   },
                   [&](const MotionStudyJob& j) {
                     outcome.motion_options = j.options;
                     outcome.motion = compute_motion_study(j.options, j.base, progress);
                   }},
               job);
  } catch (const StudyCancelled&) {
    outcome.cancelled = true;
  } catch (const InputError& e) {
    outcome.error = std::string("error: ") + e.what();
  } catch (const std::exception& e) {
    outcome.error = std::string("runtime error: ") + e.what();
  }
  return outcome;
}

}  // namespace avt
