#include "render/render_diff.hpp"

#include <fmt/format.h>

#include <map>
#include <vector>

#include "render/format_number.hpp"
#include "render/render_log.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

static std::string parts_and_polygons(const FrameInfo& f) {
  return fmt::format("{} part{}, {} polygons", format_count(f.components),
                     f.components == 1 ? "" : "s", format_count(f.polygons));
}

DiffText render_step(const Report& report, const Style& style) {
  std::map<uint32_t, std::vector<const Event*>> by_flow;
  for (const Event& e : report.timeline.events)
    if (e.frame == 1) by_flow[e.flow].push_back(&e);
  DiffText step;
  for (const std::string& line : describe_step(report.timeline, by_flow, report.scale(), style))
    step.text += "    " + line + "\n";
  step.changed = !step.text.empty();
  if (!step.changed) step.text = "    no part changed\n";
  return step;
}

DiffText render_diff(const Report& report, const DiffSides& sides, const Style& style) {
  DiffText out;
  if (sides.external)
    out.text = style.bold(escape_text(
                   fmt::format("diff --meshlog a/{} b/{}", sides.path, sides.new_path))) +
               "\n";
  bool all_ok = true;
  for (const FrameInfo& f : report.frames) all_ok = all_ok && f.status.ok();
  if (!all_ok) {
    for (const FrameInfo& f : report.frames)
      if (!f.status.ok())
        out.text += fmt::format("{} {}: {}\n", style.paint(to_string(f.status.kind), "31"),
                                escape_text(f.name), escape_text(f.status.reason));
    return out;
  }
  if (sides.added) {
    out.text += style.paint("new file", "32") + ": " + parts_and_polygons(report.frames[1]) + "\n";
  } else if (sides.deleted) {
    out.text +=
        style.paint("deleted file", "31") + ": " + parts_and_polygons(report.frames[0]) + "\n";
  } else {
    const FrameInfo &a = report.frames[0], &b = report.frames[1];
    if (!sides.external)
      out.text += style.paint(escape_text(fmt::format("{} → {}", a.name, b.name)), "33") + ": ";
    out.text += fmt::format("parts {} → {}, polygons {} → {}\n", format_count(a.components),
                            format_count(b.components), format_count(a.polygons),
                            format_count(b.polygons));
  }
  DiffText step = render_step(report, style);
  out.text += step.text;
  out.changed = step.changed;
  return out;
}

}  // namespace meshlog
