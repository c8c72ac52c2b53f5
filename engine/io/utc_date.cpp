#include "engine/io/utc_date.h"

#include <charconv>
#include <chrono>

namespace avt {

namespace {

constexpr double kJulianDateOfUnixEpoch = 2440587.5;  // days, JD of 1970-01-01T00:00:00 UTC

// Reads exactly `digits` decimal digits at `at` (advancing it); false when they are not there.
bool read_digits(std::string_view text, std::size_t& at, int digits, int& value) {
  if (at + digits > text.size()) return false;
  const char* first = text.data() + at;
  for (int i = 0; i < digits; ++i)
    if (first[i] < '0' || first[i] > '9') return false;
  std::from_chars(first, first + digits, value);
  at += digits;
  return true;
}

bool read_char(std::string_view text, std::size_t& at, char c) {
  if (at >= text.size() || text[at] != c) return false;
  ++at;
  return true;
}

}  // namespace

std::optional<double> julian_date_utc(std::string_view text) {
  std::size_t at = 0;
  int year = 0, month = 0, day = 0;
  if (!read_digits(text, at, 4, year) || !read_char(text, at, '-') || !read_digits(text, at, 2, month) ||
      !read_char(text, at, '-') || !read_digits(text, at, 2, day))
    return std::nullopt;
  // The calendar's own check (month lengths, leap years).
  const std::chrono::year_month_day date{std::chrono::year(year), std::chrono::month(static_cast<unsigned>(month)),
                                         std::chrono::day(static_cast<unsigned>(day))};
  if (!date.ok()) return std::nullopt;
  double seconds_of_day = 0;
  if (at < text.size() && (text[at] == 'T' || text[at] == ' ')) {
    ++at;
    int hour = 0, minute = 0, second = 0;
    if (!read_digits(text, at, 2, hour) || !read_char(text, at, ':') || !read_digits(text, at, 2, minute))
      return std::nullopt;
    double fraction = 0;
    if (read_char(text, at, ':')) {
      if (!read_digits(text, at, 2, second)) return std::nullopt;
      if (read_char(text, at, '.')) {
        // At least one digit; each further one a tenth of the last.
        double scale = 0.1;
        const std::size_t first = at;
        for (; at < text.size() && text[at] >= '0' && text[at] <= '9'; ++at, scale /= 10)
          fraction += (text[at] - '0') * scale;
        if (at == first) return std::nullopt;
      }
    }
    if (hour > 23 || minute > 59 || second > 59) return std::nullopt;
    seconds_of_day = hour * 3600.0 + minute * 60.0 + second + fraction;
    read_char(text, at, 'Z');
  }
  if (at != text.size()) return std::nullopt;
  const double days = std::chrono::sys_days(date).time_since_epoch().count();
  return kJulianDateOfUnixEpoch + days + seconds_of_day / 86400.0;
}

}  // namespace avt
