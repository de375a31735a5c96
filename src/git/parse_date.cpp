#include "git/parse_date.hpp"

#include <time.h>

#include <cctype>
#include <string>

namespace meshlog {

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
    text.remove_suffix(1);
  }
  return text;
}

// Reads exactly `digits` decimal digits at pos; advances pos.
std::optional<int> read_number(std::string_view text, std::size_t& pos, int digits) {
  int value = 0;
  for (int i = 0; i < digits; ++i, ++pos) {
    if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) {
      return std::nullopt;
    }
    value = value * 10 + (text[pos] - '0');
  }
  return value;
}

bool all_digits(std::string_view text) {
  if (text.empty() || text.size() > 18) {
    return false;  // more than 18 digits would overflow int64
  }
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return true;
}

// Days from 1970-01-01 to y-m-d in the proleptic Gregorian calendar (Howard Hinnant's
// days_from_civil), so explicit-zone dates never depend on the machine's TZ.
int64_t days_from_civil(int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<int64_t>(doe) - 719468;
}

std::optional<int64_t> parse_relative(std::string_view text, int64_t now) {
  if (text == "now") {
    return now;
  }
  if (text == "yesterday") {
    return now - 86400;
  }
  std::size_t pos = 0;
  int64_t count = 0;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos])) && pos < 9) {
    count = count * 10 + (text[pos++] - '0');
  }
  if (pos == 0) {
    return std::nullopt;
  }
  std::string_view rest = trim(text.substr(pos));
  constexpr std::string_view kAgo = " ago";
  if (rest.size() <= kAgo.size() || rest.substr(rest.size() - kAgo.size()) != kAgo) {
    return std::nullopt;
  }
  std::string unit(trim(rest.substr(0, rest.size() - kAgo.size())));
  if (unit.size() > 1 && unit.back() == 's') {
    unit.pop_back();
  }
  int64_t seconds = 0;
  if (unit == "second") {
    seconds = 1;
  } else if (unit == "minute") {
    seconds = 60;
  } else if (unit == "hour") {
    seconds = 3600;
  } else if (unit == "day") {
    seconds = 86400;
  } else if (unit == "week") {
    seconds = 7 * 86400;
  } else if (unit == "month") {
    seconds = 30 * 86400;
  } else if (unit == "year") {
    seconds = 365 * 86400;
  } else {
    return std::nullopt;
  }
  return now - count * seconds;
}

std::optional<int64_t> parse_iso(std::string_view text) {
  std::size_t pos = 0;
  auto year = read_number(text, pos, 4);
  if (!year || pos >= text.size() || text[pos++] != '-') {
    return std::nullopt;
  }
  auto month = read_number(text, pos, 2);
  if (!month || pos >= text.size() || text[pos++] != '-') {
    return std::nullopt;
  }
  auto day = read_number(text, pos, 2);
  if (!day || *month < 1 || *month > 12 || *day < 1 || *day > 31) {
    return std::nullopt;
  }
  int hour = 0, minute = 0, second = 0;
  if (pos < text.size() && (text[pos] == 'T' || text[pos] == ' ') && pos + 1 < text.size() &&
      std::isdigit(static_cast<unsigned char>(text[pos + 1]))) {
    ++pos;
    auto h = read_number(text, pos, 2);
    if (!h || pos >= text.size() || text[pos++] != ':') {
      return std::nullopt;
    }
    auto m = read_number(text, pos, 2);
    if (!m) {
      return std::nullopt;
    }
    hour = *h;
    minute = *m;
    if (pos < text.size() && text[pos] == ':') {
      ++pos;
      auto s = read_number(text, pos, 2);
      if (!s) {
        return std::nullopt;
      }
      second = *s;
      if (pos < text.size() && text[pos] == '.') {  // fractions of a second: dropped
        ++pos;
        while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) {
          ++pos;
        }
      }
    }
    if (hour > 23 || minute > 59 || second > 60) {
      return std::nullopt;
    }
  }
  std::string_view zone = trim(text.substr(pos));
  if (zone.empty()) {
    // git reads a date without a zone as local time.
    struct tm local = {};
    local.tm_year = *year - 1900;
    local.tm_mon = *month - 1;
    local.tm_mday = *day;
    local.tm_hour = hour;
    local.tm_min = minute;
    local.tm_sec = second;
    local.tm_isdst = -1;
    time_t t = mktime(&local);
    if (t == static_cast<time_t>(-1)) {
      return std::nullopt;
    }
    return static_cast<int64_t>(t);
  }
  int offset_minutes = 0;
  if (zone != "Z" && zone != "z" && zone != "UTC" && zone != "GMT") {
    if (zone[0] != '+' && zone[0] != '-') {
      return std::nullopt;
    }
    int sign = zone[0] == '-' ? -1 : 1;
    std::size_t zpos = 1;
    auto zh = read_number(zone, zpos, 2);
    if (zpos < zone.size() && zone[zpos] == ':') {
      ++zpos;
    }
    auto zm = read_number(zone, zpos, 2);
    if (!zh || !zm || zpos != zone.size() || *zh > 14 || *zm > 59) {
      return std::nullopt;
    }
    offset_minutes = sign * (*zh * 60 + *zm);
  }
  int64_t days = days_from_civil(*year, static_cast<unsigned>(*month), static_cast<unsigned>(*day));
  return days * 86400 + hour * 3600 + minute * 60 + second - offset_minutes * 60;
}

}  // namespace

std::optional<int64_t> parse_date(std::string_view text, int64_t now) {
  text = trim(text);
  if (!text.empty() && text.front() == '@' && all_digits(text.substr(1))) {
    return std::stoll(std::string(text.substr(1)));
  }
  if (all_digits(text)) {
    return std::stoll(std::string(text));
  }
  if (auto iso = parse_iso(text)) {
    return iso;
  }
  return parse_relative(text, now);
}

}  // namespace meshlog
