#include "render/render_log.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "analysis/compress_timeline.hpp"
#include "render/format_number.hpp"

namespace meshlog {

std::string part_label(const Timeline& timeline, uint32_t flow_id, const Style& style) {
  std::string label = fmt::format("part {}", flow_id);
  if (flow_id >= 1 && flow_id <= timeline.flows.size()) {
    const std::string& name = timeline.flows[flow_id - 1].name;
    if (!name.empty()) label += fmt::format(" \"{}\"", name);
  }
  return style.flow(label, flow_id);
}

static std::string format_volume(double v) { return fmt::format("{:.4g}", v); }

static std::string describe(const Timeline& timeline, const Event& e, bool duplicate,
                            double scale, const Style& style) {
  std::string glyph = style.op(op_glyph(e.op), e.op);
  std::string part = part_label(timeline, e.flow, style);
  auto template_label = [&] { return part_label(timeline, uint32_t(e.template_flow), style); };
  switch (e.op) {
    case Op::added:
      return fmt::format("{} {} added at {}", glyph, part, format_vec(e.centroid, scale));
    case Op::deleted: {
      // The life-span of §5.1: versions from the part's first to its last.
      uint32_t lived = 0;
      if (e.flow >= 1 && e.flow <= timeline.flows.size()) {
        const auto& c = timeline.flows[e.flow - 1].components;
        if (!c.empty()) lived = c.back().first - c.front().first + 1;
      }
      return fmt::format("{} {} deleted after {} version{} (was at {})", glyph, part, lived,
                         lived == 1 ? "" : "s", format_vec(e.centroid, scale));
    }
    case Op::duplicated:
      return fmt::format("{} {} duplicated from {}, offset {}", glyph, part, template_label(),
                         format_vec(e.translation, scale));
    case Op::instanced:
      return fmt::format("{} {} is an instance of {}", glyph, part, template_label());
    case Op::repeated_copy:
      return fmt::format("{} {} repeated copy ×{} of {}, step {}", glyph, part, e.multiple,
                         template_label(), format_vec(e.step, scale));
    case Op::translated:
      if (duplicate) return {};
      return fmt::format("{} {} moved by {}", glyph, part, format_vec(e.translation, scale));
    case Op::polycount_increased:
    case Op::polycount_decreased:
      return fmt::format("{} {} polycount {} → {}", glyph, part, format_count(e.polygons[0]),
                         format_count(e.polygons[1]));
    case Op::size_increased:
    case Op::size_decreased:
      return fmt::format("{} {} {}, box volume {} → {}", glyph, part,
                         e.op == Op::size_increased ? "grew" : "shrank", format_volume(e.volume[0]),
                         format_volume(e.volume[1]));
  }
  return {};
}

std::vector<std::string> describe_part_events(const Timeline& timeline,
                                              const std::vector<const Event*>& events,
                                              double scale, const Style& style) {
  bool duplicate = false, repeated = false;
  Vec3 offset = Vec3::Zero();
  for (const Event* e : events) {
    if (e->op == Op::duplicated) duplicate = true;
    if (e->op == Op::repeated_copy) repeated = true;
    if (e->op == Op::translated) offset = e->translation;
  }
  std::vector<std::string> lines;
  for (const Event* e : events) {
    if (e->op == Op::duplicated && repeated) continue;
    Event shown = *e;
    if (e->op == Op::duplicated) shown.translation = offset;
    std::string line = describe(timeline, shown, duplicate, scale, style);
    if (!line.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

std::string render_log(const Report& report, const Style& style) {
  // Events of each analysed frame, grouped by flow (events are sorted by frame, flow, op).
  std::vector<std::map<uint32_t, std::vector<const Event*>>> by_frame(report.keyframes.size());
  for (const Event& e : report.timeline.events) by_frame[e.frame][e.flow].push_back(&e);

  std::vector<int32_t> analysed_index(report.frames.size(), -1);
  for (size_t k = 0; k < report.analysed.size(); ++k) analysed_index[report.analysed[k]] = int(k);

  double scale = report.scale();
  std::string out;
  for (size_t i = 0; i < report.frames.size(); ++i) {
    const FrameInfo& f = report.frames[i];
    std::string head = style.paint(fmt::format("frame {}", i), "33");
    if (f.status != "ok") {
      out += fmt::format("{} {}: {}: {}\n", head, f.name, style.paint(f.status, "31"), f.error);
      continue;
    }
    out += fmt::format("{} {}: {} parts, {} polygons\n", head, f.name, format_count(f.components),
                       format_count(f.polygons));
    int32_t k = analysed_index[i];
    if (k <= 0) continue;  // the first analysed frame has no step before it
    if (by_frame[k].empty()) {
      out += "    no part changed\n";
      continue;
    }
    for (const auto& [flow, events] : by_frame[k]) {
      for (const std::string& line : describe_part_events(report.timeline, events, scale, style))
        out += "    " + line + "\n";
    }
  }
  return out;
}

}  // namespace meshlog

namespace meshlog {

std::string render_compressed_log(const Report& report, const Style& style) {
  uint32_t n = uint32_t(report.keyframes.size());
  CompressedTimeline ct = compress_timeline(report.timeline, n);
  double scale = report.scale();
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
                            ? fmt::format("{} → {}", a.name, b.name)
                            : fmt::format("{} → {} ({} steps)", a.name, b.name, col.to - col.from);
    out += style.paint(fmt::format("step {}", c + 1), "33") + " " + range + "\n";
    if (by_column[c].empty()) out += "    no part changed\n";
    for (const auto& [flow, events] : by_column[c])
      for (const std::string& line : describe_part_events(report.timeline, events, scale, style))
        out += "    " + line + "\n";
  }
  return out;
}

}  // namespace meshlog
