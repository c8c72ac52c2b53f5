#pragma once
// The Study panel's background worker: one job at a time (a spatial Q sweep or a motion
// study) on a thread of its own, below the UI and the simulation in priority, with its own
// OSMesa context (the environment it builds lives on that thread only). The UI polls its
// progress and takes the outcome; it never waits for it.
#include <atomic>
#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/studio/study/study_job.h"

namespace avt {

struct StudyProgressView {
  bool busy = false;
  std::string what;      // "spatial Q map", "motion study"
  int done = 0;          // units (cells, pattern episodes) finished
  int total = 0;
  double elapsed_s = 0;  // s of wall time since the job started
  double left_s = 0;     // s, estimated from the rate so far (0 until a unit is done)
};

class StudyWorker {
 public:
  StudyWorker() = default;
  ~StudyWorker();  // cancels the job in progress and joins
  StudyWorker(const StudyWorker&) = delete;
  StudyWorker& operator=(const StudyWorker&) = delete;

  // Starts `job`; false (and nothing started) while another one runs.
  bool start(StudyJob job);
  // Asks the running job to stop after its current unit.
  void cancel() { cancel_ = true; }
  bool busy() const { return busy_; }
  StudyProgressView progress() const;
  // The outcome of the job that finished since the last call, once.
  std::optional<StudyOutcome> take_finished();

 private:
  void run(StudyJob job);
  StudyOutcome compute(const StudyJob& job);

  std::thread thread_;
  std::atomic<bool> busy_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<int> done_{0};
  std::atomic<int> total_{0};
  std::string what_;                                  // set before the thread starts
  std::chrono::steady_clock::time_point started_;     // idem
  mutable std::mutex mutex_;
  std::optional<StudyOutcome> finished_;
};

}  // namespace avt
