// ISO 8601 UTC dates into Julian dates, against the epochs the almanacs tabulate.
#include "engine/io/utc_date.h"

#include <gtest/gtest.h>

namespace avt {
namespace {

TEST(UtcDate, KnownEpochs) {
  // J2000.0 is JD 2451545.0 (noon), the Unix epoch JD 2440587.5 (midnight).
  EXPECT_EQ(julian_date_utc("2000-01-01T12:00:00Z"), 2451545.0);
  EXPECT_EQ(julian_date_utc("1970-01-01"), 2440587.5);
  EXPECT_EQ(julian_date_utc("2000-01-01 12:00"), 2451545.0);
  // A leap day exists in 2024 and the day after it is one later.
  EXPECT_EQ(*julian_date_utc("2024-03-01") - *julian_date_utc("2024-02-29"), 1.0);
  EXPECT_NEAR(*julian_date_utc("2000-01-01T18:00:00.5") - 2451545.0, 0.25 + 0.5 / 86400, 1e-9);
}

TEST(UtcDate, RejectsWhatIsNotADate) {
  for (const char* bad : {"", "2023-02-29", "2026-13-01", "2026-01-32", "2026-1-01", "2026-01-01T24:00", "2026-01-01T12",
                          "2026-01-01T12:00:00.", "2026-01-01T12:00:00+01:00", "next tuesday"})
    EXPECT_FALSE(julian_date_utc(bad).has_value()) << bad;
}

}  // namespace
}  // namespace avt
