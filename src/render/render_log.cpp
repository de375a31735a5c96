#include "render/render_log.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/compress_timeline.hpp"
#include "render/format_number.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

std::string part_label(const Timeline& timeline, uint32_t flow_id, const Style& style) {
  std::string label = fmt::format("part {}", flow_id);
  if (flow_id >= 1 && flow_id <= timeline.flows.size()) {
    const std::string& name = timeline.flows[flow_id - 1].name;
    if (!name.empty()) label += fmt::format(" \"{}\"", escape_text(name));
  }
  return style.flow(label, flow_id);
}

namespace {

// One described event: the glyph, the text after the part label, and detail lines (regions).
struct Described {
  Op op = Op::added;
  std::string glyph;
  std::string text;
  std::vector<std::string> details;
};

// "z", "-x", or the axis as a vector when it is none of the model's axes (within 0.5°).
std::string axis_name(const Vec3& axis) {
  static constexpr const char* kNames[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(axis[k]) >= std::cos(0.5 * M_PI / 180)) {
      return fmt::format("{}{}", axis[k] < 0 ? "−" : "", kNames[k]);
    }
  }
  return fmt::format("({:.3f}, {:.3f}, {:.3f})", axis.x(), axis.y(), axis.z());
}

std::string degrees_text(double degrees) {
  if (degrees < 1) return fmt::format("{:.2g}°", degrees);
  std::string s = fmt::format("{:.1f}", degrees);
  if (s.size() > 2 && s.substr(s.size() - 2) == ".0") s.resize(s.size() - 2);
  return s + "°";
}

std::string box_text(const Vec3& size, const Scale& scale) {
  return fmt::format("{} × {} × {}", format_length(size.x(), scale),
                     format_length(size.y(), scale), format_length(size.z(), scale));
}

// "+1 in x, −0.5 in z": the sides that changed by more than the printed precision.
std::string size_delta_text(const Vec3& before, const Vec3& after, const Scale& scale) {
  static constexpr const char* kNames[3] = {"x", "y", "z"};
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const std::string d = format_length(after[k] - before[k], scale);
    if (d == "0") continue;
    if (!out.empty()) out += ", ";
    out += fmt::format("{}{} in {}", d[0] == '-' ? "−" : "+", d[0] == '-' ? d.substr(1) : d,
                       kNames[k]);
  }
  return out;
}

// The largest regions, one line each. For a resize (sizes given: before, after), a single
// region as large as the part itself says nothing the size line does not, and is left out: as
// large as its new box (a part that grew), or as the old and new boxes together (one that shrank,
// or was redrawn all over: the wine rack's bottles at 211f742, slimmer and taller).
std::vector<std::string> region_lines(const std::vector<Region>& regions,
                                      const std::array<Vec3, 2>* sizes, const Scale& scale) {
  constexpr size_t kShown = 3;
  std::vector<std::string> out;
  if (sizes && regions.size() == 1) {
    const std::string box = box_text(regions[0].box_max - regions[0].box_min, scale);
    if (box == box_text((*sizes)[1], scale) ||
        box == box_text((*sizes)[0].cwiseMax((*sizes)[1]), scale))
      return out;
  }
  for (size_t i = 0; i < regions.size() && i < kShown; ++i) {
    const Region& r = regions[i];
    std::string area;
    if (r.area_added > 0) area += "+" + format_area(r.area_added, scale);
    if (r.area_removed > 0)
      area += std::string(area.empty() ? "" : " ") + "−" + format_area(r.area_removed, scale);
    out.push_back(fmt::format("changed near {}: {}, surface {}, by up to {}",
                              format_vec(r.centroid, scale), box_text(r.box_max - r.box_min, scale),
                              area.empty() ? "0" : area, format_length(r.max_deviation, scale)));
  }
  if (regions.size() > kShown) {
    out.push_back(fmt::format("and {} smaller region{}", regions.size() - kShown,
                              regions.size() - kShown == 1 ? "" : "s"));
  }
  return out;
}

Described describe(const Timeline& timeline, const Event& e, bool duplicate, const Scale& scale,
                   const Style& style) {
  Described d{e.op, style.op(op_glyph(e.op), e.op), {}, {}};
  auto template_label = [&] { return part_label(timeline, uint32_t(e.template_flow), style); };
  switch (e.op) {
    case Op::added:
      d.text = fmt::format("added at {}", format_vec(e.centroid, scale));
      break;
    case Op::deleted: {
      // The life-span of §5.1: versions from the part's first to its last.
      uint32_t lived = 0;
      if (e.flow >= 1 && e.flow <= timeline.flows.size()) {
        const auto& c = timeline.flows[e.flow - 1].components;
        if (!c.empty()) lived = c.back().first - c.front().first + 1;
      }
      d.text = fmt::format("deleted after {} version{} (was at {})", lived, lived == 1 ? "" : "s",
                           format_vec(e.centroid, scale));
      break;
    }
    case Op::duplicated:
      d.text = fmt::format("duplicated from {}, offset {}", template_label(),
                           format_vec(e.translation, scale));
      break;
    case Op::instanced:
      d.text = fmt::format("is an instance of {}", template_label());
      break;
    case Op::repeated_copy:
      d.text = fmt::format("repeated copy ×{} of {}, step {}", e.multiple, template_label(),
                           format_vec(e.step, scale));
      break;
    case Op::translated:
      if (duplicate) return {};
      d.text = fmt::format("moved by {}", format_vec(e.translation, scale));
      break;
    case Op::rotated:
      d.text = fmt::format("turned {} about {}", degrees_text(e.rotation_degrees),
                           axis_name(e.rotation_axis));
      break;
    case Op::polycount_increased:
    case Op::polycount_decreased:
      d.text = fmt::format("polycount {} → {}{}", format_count(e.polygons[0]),
                           format_count(e.polygons[1]), e.same_shape ? ", same surface" : "");
      break;
    case Op::size_increased:
    case Op::size_decreased: {
      const std::string delta = size_delta_text(e.size[0], e.size[1], scale);
      d.text = fmt::format("{} {} → {}{}", e.op == Op::size_increased ? "grew" : "shrank",
                           box_text(e.size[0], scale), box_text(e.size[1], scale),
                           delta.empty() ? "" : ", " + delta);
      d.details = region_lines(e.regions, &e.size, scale);
      break;
    }
    case Op::reshaped:
      d.text = fmt::format("reshaped within its box {}", box_text(e.size[1], scale));
      d.details = region_lines(e.regions, nullptr, scale);
      break;
    case Op::model_transformed: {
      std::vector<std::string> what;
      const Eigen::AngleAxisd turn(e.transform.rotation);
      if (turn.angle() > 1e-9) {
        Vec3 axis = turn.axis();
        double degrees = turn.angle() * 180 / M_PI;
        if (degrees > 180) {
          degrees = 360 - degrees;
          axis = -axis;
        }
        what.push_back(fmt::format("turned {} about {}", degrees_text(degrees), axis_name(axis)));
      }
      if (e.transform.scale != 1) what.push_back(fmt::format("scaled ×{:.4g}", e.transform.scale));
      if (what.empty()) what.push_back(fmt::format("moved by {}", format_vec(e.transform.translation, scale)));
      std::string text;
      for (size_t i = 0; i < what.size(); ++i) text += (i ? ", " : "") + what[i];
      d.text = text + "; parts compared after it";
      break;
    }
  }
  return d;
}

std::vector<Described> describe_events(const Timeline& timeline,
                                       const std::vector<const Event*>& events, const Scale& scale,
                                       const Style& style) {
  bool duplicate = false, repeated = false;
  Vec3 offset = Vec3::Zero();
  for (const Event* e : events) {
    if (e->op == Op::duplicated) duplicate = true;
    if (e->op == Op::repeated_copy) repeated = true;
    if (e->op == Op::translated) offset = e->translation;
  }
  std::vector<Described> out;
  for (const Event* e : events) {
    if (e->op == Op::duplicated && repeated) continue;
    Event shown = *e;
    if (e->op == Op::duplicated) shown.translation = offset;
    Described d = describe(timeline, shown, duplicate, scale, style);
    if (!d.text.empty()) out.push_back(std::move(d));
  }
  return out;
}

std::string subject_of(const Timeline& timeline, uint32_t flow, const Style& style) {
  return flow == 0 ? std::string("model") : part_label(timeline, flow, style);
}

}  // namespace

std::vector<std::string> describe_part_events(const Timeline& timeline,
                                              const std::vector<const Event*>& events,
                                              const Scale& scale, const Style& style) {
  std::vector<std::string> lines;
  const uint32_t flow = events.empty() ? 0 : events.front()->flow;
  for (const Described& d : describe_events(timeline, events, scale, style)) {
    lines.push_back(fmt::format("{} {} {}", d.glyph, subject_of(timeline, flow, style), d.text));
    for (const std::string& detail : d.details) lines.push_back("    " + detail);
  }
  return lines;
}

std::vector<std::string> describe_step(const Timeline& timeline,
                                       const std::map<uint32_t, std::vector<const Event*>>& by_flow,
                                       const Scale& scale, const Style& style) {
  // Parts whose whole description in this step is the same (and has no details, which name
  // places) and that share a name are folded into one line: "16 × "link" (parts 3, 4, …)".
  struct Entry {
    uint32_t flow;
    std::vector<Described> lines;
  };
  std::vector<Entry> entries;
  for (const auto& [flow, events] : by_flow) {
    entries.push_back({flow, describe_events(timeline, events, scale, style)});
  }
  auto key_of = [&](const Entry& e) {
    std::string key;
    if (e.flow == 0) return key;
    for (const Described& d : e.lines) {
      // Births and deaths name places and templates: each stays on its own line.
      const bool birth_or_death = d.op == Op::added || d.op == Op::deleted ||
                                  d.op == Op::duplicated || d.op == Op::instanced ||
                                  d.op == Op::repeated_copy;
      if (!d.details.empty() || birth_or_death) return std::string();
      key += d.glyph + d.text + "\n";
    }
    if (key.empty()) return key;
    const std::string& name = timeline.flows[e.flow - 1].name;
    return name + "\x1f" + key;
  };
  std::map<std::string, std::vector<uint32_t>> folds;
  std::vector<std::string> keys;
  for (const Entry& e : entries) {
    keys.push_back(e.flow >= 1 && e.flow <= timeline.flows.size() ? key_of(e) : std::string());
    if (!keys.back().empty()) folds[keys.back()].push_back(e.flow);
  }
  std::vector<std::string> lines;
  for (size_t i = 0; i < entries.size(); ++i) {
    const Entry& e = entries[i];
    std::string subject = subject_of(timeline, e.flow, style);
    if (!keys[i].empty()) {
      const std::vector<uint32_t>& members = folds[keys[i]];
      if (members.size() >= 2) {
        if (members.front() != e.flow) continue;  // shown with the first member
        const std::string& name = timeline.flows[e.flow - 1].name;
        std::string ids;
        for (size_t m = 0; m < members.size(); ++m) ids += (m ? ", " : "") + std::to_string(members[m]);
        subject = name.empty() ? fmt::format("{} parts ({})", members.size(), ids)
                               : fmt::format("{} × \"{}\" (parts {})", members.size(),
                                             escape_text(name), ids);
        subject = style.flow(subject, e.flow);
      }
    }
    for (const Described& d : e.lines) {
      lines.push_back(fmt::format("{} {} {}", d.glyph, subject, d.text));
      for (const std::string& detail : d.details) lines.push_back("    " + detail);
    }
  }
  return lines;
}

std::string render_log(const Report& report, const Style& style) {
  // Events of each analysed frame, grouped by flow (events are sorted by frame, flow, op).
  std::vector<std::map<uint32_t, std::vector<const Event*>>> by_frame(report.keyframes.size());
  for (const Event& e : report.timeline.events) by_frame[e.frame][e.flow].push_back(&e);

  std::vector<int32_t> analysed_index(report.frames.size(), -1);
  for (size_t k = 0; k < report.analysed.size(); ++k) analysed_index[report.analysed[k]] = int(k);

  const Scale scale = report.scale();
  std::string out;
  for (size_t i = 0; i < report.frames.size(); ++i) {
    const FrameInfo& f = report.frames[i];
    std::string head = style.paint(fmt::format("frame {}", i), "33");
    if (!f.status.ok()) {
      out += fmt::format("{} {}: {}: {}\n", head, escape_text(f.name),
                         style.paint(to_string(f.status.kind), "31"), escape_text(f.status.reason));
      continue;
    }
    out += fmt::format("{} {}: {}, {}\n", head, escape_text(f.name),
                       format_count(f.components, "part", "parts"),
                       format_count(f.polygons, "polygon", "polygons"));
    int32_t k = analysed_index[i];
    if (k <= 0) continue;  // the first analysed frame has no step before it
    if (size_t(k) < report.timeline.restores.size() && report.timeline.restores[size_t(k)] >= 0) {
      out += fmt::format("    restores frame {}\n",
                         report.analysed[size_t(report.timeline.restores[size_t(k)])]);
    }
    if (by_frame[k].empty()) {
      out += "    no part changed\n";
      continue;
    }
    for (const std::string& line : describe_step(report.timeline, by_frame[k], scale, style))
      out += "    " + line + "\n";
  }
  return out;
}

}  // namespace meshlog

namespace meshlog {

std::string render_compressed_log(const Report& report, const Style& style) {
  uint32_t n = uint32_t(report.keyframes.size());
  CompressedTimeline ct = compress_timeline(report.timeline, n);
  const Scale scale = report.scale();
  // Events of each column, grouped by row (its flow, or the template an instance folds into).
  std::vector<std::map<uint32_t, std::vector<const Event*>>> by_column(ct.columns.size());
  for (const PlacedEvent& pe : ct.events)
    by_column[pe.column][ct.rows[pe.row].flow].push_back(&pe.event);

  std::string out;
  size_t folded = 0;
  for (const TimelineRow& row : ct.rows) folded += row.folded.size();
  out += fmt::format("{} frames in {} steps; {} parts in {} rows ({} instances folded)\n",
                     report.frames.size(), ct.columns.size(), report.timeline.flows.size(),
                     ct.rows.size(), folded);
  for (size_t c = 0; c < ct.columns.size(); ++c) {
    const TimelineColumn& col = ct.columns[c];
    const FrameInfo& a = report.frames[report.analysed[col.from]];
    const FrameInfo& b = report.frames[report.analysed[col.to]];
    std::string range = col.to == col.from + 1
                            ? fmt::format("{} → {}", escape_text(a.name), escape_text(b.name))
                            : fmt::format("{} → {} ({} steps)", escape_text(a.name),
                                          escape_text(b.name), col.to - col.from);
    out += style.paint(fmt::format("step {}", c + 1), "33") + " " + range + "\n";
    if (by_column[c].empty()) out += "    no part changed\n";
    for (const std::string& line : describe_step(report.timeline, by_column[c], scale, style))
      out += "    " + line + "\n";
  }
  return out;
}

}  // namespace meshlog
