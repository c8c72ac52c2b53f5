#pragma once
// Commands from the UI thread to the simulation thread: pushing never waits for the
// simulation, and the simulation can sleep until a command arrives or a deadline passes.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <vector>

namespace avt {

template <typename T>
class CommandQueue {
 public:
  void push(T command) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pending_.push_back(std::move(command));
    }
    wake_.notify_one();
  }
  // Moves every pending command into `out` (cleared first), oldest first.
  void drain(std::vector<T>& out) {
    out.clear();
    std::lock_guard<std::mutex> lock(mutex_);
    out.swap(pending_);
  }
  // Sleeps up to `timeout`, or less if a command is (or becomes) pending or wake() is called.
  void wait_for(std::chrono::duration<double> timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait_for(lock, timeout, [this] { return !pending_.empty() || woken_; });
    woken_ = false;
  }
  void wake() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      woken_ = true;
    }
    wake_.notify_one();
  }
  bool empty() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pending_.empty();
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  std::vector<T> pending_;
  bool woken_ = false;
};

}  // namespace avt
