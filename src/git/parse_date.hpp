// Parsing the date strings git accepts for --since / --until (a useful subset of git's
// approxidate).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace meshlog {

// Returns unix seconds, or nullopt when text is not one of:
//   "1704067200", "@1704067200"          unix timestamps (all digits = a timestamp, as git does
//                                         for numbers too large to be a year or day)
//   "2024-01-02"                          ISO-8601 date, midnight
//   "2024-01-02 10:20[:30]", "...T..."    date and time, optional fraction of seconds
//   any of those + "Z", "+02:00", "+0200", " -0500"   explicit zone; without one, local time
//   "now", "yesterday", "<n> <unit>[s] ago" (second minute hour day week month year; a month is
//                                         30 days and a year 365 days, git counts calendars)
// now: unix seconds the relative forms count back from.
std::optional<int64_t> parse_date(std::string_view text, int64_t now);

}  // namespace meshlog
