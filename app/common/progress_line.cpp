#include "app/common/progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace avt {

ProgressLine::ProgressLine(std::string label, long total, std::string unit)
    : label_(std::move(label)),
      total_(total),
      unit_(std::move(unit)),
      terminal_(isatty(fileno(stderr))),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(long done, const std::string& extra) {
  const auto now = std::chrono::steady_clock::now();
  const long decile = total_ > 0 ? done * 10 / total_ : 0;
  // Redraw at most 10 times a second on a terminal, once per decile in logs.
  if (terminal_ ? (now - last_draw_ < std::chrono::milliseconds(100) && done < total_)
                : decile == last_logged_decile_)
    return;
  last_draw_ = now;
  last_logged_decile_ = decile;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double left = rate > 0 ? (total_ - done) / rate : 0;
  std::fprintf(stderr, "%s%s %ld/%ld %s | %.1f %s/s | %.0f s left%s%s%s", terminal_ ? "\r" : "", label_.c_str(),
               done, total_, unit_.c_str(), rate, unit_.c_str(), left, extra.empty() ? "" : " | ",
               extra.c_str(), terminal_ ? "\033[K" : "\n");
  std::fflush(stderr);
  drew_ = true;
}

void ProgressLine::finish() {
  if (terminal_ && drew_) std::fputc('\n', stderr);
  drew_ = false;
}

}  // namespace avt
