#include "history/select_part.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <set>

#include "util/errors.hpp"

namespace meshlog {

std::optional<Vec3> parse_point(std::string_view text) {
  Vec3 p;
  for (int i = 0; i < 3; ++i) {
    while (!text.empty() && text[0] == ' ') text.remove_prefix(1);
    double v = 0;
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    p[i] = v;
    text.remove_prefix(size_t(end - text.data()));
    if (i < 2) {
      if (text.empty() || text[0] != ',') return std::nullopt;
      text.remove_prefix(1);
    }
  }
  if (!text.empty()) return std::nullopt;
  return p;
}

std::string list_names(const std::set<std::string>& names) {
  std::string known;
  for (const std::string& n : names) {
    if (known.size() > 200) {
      known += ", …";
      break;
    }
    known += (known.empty() ? "" : ", ") + n;
  }
  return known;
}

int64_t nearest_part(const Keyframe& frame, const Vec3& point) {
  const int e = frame.unit_exponent;
  const Vec3 p(std::ldexp(point.x(), -e), std::ldexp(point.y(), -e), std::ldexp(point.z(), -e));
  double best = std::numeric_limits<double>::infinity();
  int64_t pick = -1;
  for (size_t c = 0; c < frame.components.size(); ++c) {
    const double d = (frame.components[c].centroid - p).squaredNorm();
    if (d < best) best = d, pick = int64_t(c);
  }
  return pick;
}

std::vector<uint32_t> select_parts(const Report& report, const std::string& selector) {
  const Timeline& t = report.timeline;
  if (selector.starts_with("@")) {
    std::optional<Vec3> p = parse_point(std::string_view(selector).substr(1));
    if (!p) throw usage_error(fmt::format("--part '{}': expected @x,y,z", selector));
    if (report.keyframes.empty()) throw fatal("--part: no readable version to pick a part from");
    size_t k = report.keyframes.size() - 1;
    const Keyframe& newest = report.keyframes[k];
    const int64_t pick = nearest_part(newest, *p);
    if (pick < 0) throw fatal("--part: the newest version has no parts");
    return {t.flow_of[k][size_t(pick)]};
  }
  uint32_t id = 0;
  auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), id);
  if (ec == std::errc() && end == selector.data() + selector.size()) {
    if (id == 0 || id > t.flows.size())
      throw fatal(fmt::format("--part {}: no such part (ids run from 1 to {})", id,
                              t.flows.size()));
    return {id};
  }
  std::vector<uint32_t> named;
  std::set<std::string> names;
  for (const Flow& f : t.flows) {
    if (f.name == selector) named.push_back(f.id);
    if (!f.name.empty()) names.insert(f.name);
  }
  if (named.empty()) {
    std::string known = list_names(names);
    throw fatal(fmt::format("--part '{}': no part has that name{}", selector,
                            known.empty() ? " (the file names no parts)" : "; names: " + known));
  }
  return named;
}

void keep_only_parts(Report& report, const std::vector<uint32_t>& flows) {
  std::vector<Event>& events = report.timeline.events;
  std::erase_if(events, [&](const Event& e) {
    return !std::binary_search(flows.begin(), flows.end(), e.flow);
  });
}

}  // namespace meshlog
