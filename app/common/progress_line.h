#pragma once
// A progress line for long work: done/total, rate and time left. On a terminal it redraws
// in place; in logs it prints a line every 10%.
#include <chrono>
#include <string>

namespace avt {

class ProgressLine {
 public:
  ProgressLine(std::string label, long total, std::string unit);
  // `extra` is appended, e.g. "return -12.3".
  void update(long done, const std::string& extra = "");
  void finish();

 private:
  std::string label_;
  long total_;
  std::string unit_;
  bool terminal_;
  long last_logged_decile_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drew_ = false;
};

}  // namespace avt
