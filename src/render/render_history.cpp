#include "render/render_history.hpp"

#include <fmt/format.h>

#include <map>
#include <set>
#include <unordered_map>

#include "history/absences.hpp"
#include "render/format_number.hpp"
#include "render/render_log.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

std::string count_operations(const std::vector<const Event*>& events) {
  // Each part counts once per kind, however many of its ops fall in that kind.
  std::set<uint32_t> added, deleted, moved, turned, resized, reshaped, refined, coarsened, copied;
  bool model = false;
  std::map<std::pair<int32_t, std::array<double, 3>>, int> rows;  // (template, step) -> copies
  std::set<uint32_t> in_rows, duplicates;
  for (const Event* e : events) {
    switch (e->op) {
      case Op::added: added.insert(e->flow); break;
      case Op::duplicated: duplicates.insert(e->flow); break;
      case Op::deleted: deleted.insert(e->flow); break;
      case Op::translated: moved.insert(e->flow); break;
      case Op::rotated: turned.insert(e->flow); break;
      case Op::reshaped: reshaped.insert(e->flow); break;
      case Op::model_transformed: model = true; break;
      case Op::size_increased:
      case Op::size_decreased: resized.insert(e->flow); break;
      case Op::polycount_increased: refined.insert(e->flow); break;
      case Op::polycount_decreased: coarsened.insert(e->flow); break;
      case Op::repeated_copy:
        ++rows[{e->template_flow, {e->step.x(), e->step.y(), e->step.z()}}];
        in_rows.insert(e->flow);
        break;
      case Op::instanced: break;
    }
  }
  for (uint32_t f : duplicates) {
    if (!in_rows.count(f)) copied.insert(f);
    moved.erase(f);  // a duplicate's translation is its offset from the template, not a move
  }
  for (uint32_t f : in_rows) moved.erase(f);
  std::vector<std::string> parts;
  if (model) parts.push_back("model transformed");
  if (!added.empty()) parts.push_back(fmt::format("+{} part{}", added.size(),
                                                  added.size() == 1 ? "" : "s"));
  if (!copied.empty()) parts.push_back(fmt::format("{} copied", copied.size()));
  if (!deleted.empty()) parts.push_back(fmt::format("-{}", deleted.size()));
  if (!moved.empty()) parts.push_back(fmt::format("{} moved", moved.size()));
  if (!turned.empty()) parts.push_back(fmt::format("{} turned", turned.size()));
  if (!resized.empty()) parts.push_back(fmt::format("{} resized", resized.size()));
  if (!reshaped.empty()) parts.push_back(fmt::format("{} reshaped", reshaped.size()));
  if (!refined.empty()) parts.push_back(fmt::format("{} refined", refined.size()));
  if (!coarsened.empty()) parts.push_back(fmt::format("{} coarsened", coarsened.size()));
  std::map<int, int> rows_by_length;
  for (const auto& [key, copies] : rows) ++rows_by_length[copies];
  for (const auto& [copies, count] : rows_by_length)
    parts.push_back(fmt::format("{} ×{} cop{}", count, copies, copies == 1 ? "y" : "ies"));
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + parts[i];
  return out;
}

// A version's short id (its name for files given with --no-index).
static std::string version_name(const Report& report, uint32_t analysed) {
  const FrameInfo& f = report.frames[report.analysed[analysed]];
  return escape_text(f.short_id.empty() ? f.name : f.short_id);
}

// The parts missing from analysed frame k that come back later, and those back in k.
static std::vector<std::string> gap_lines(const Report& report, const std::vector<Absence>& gaps,
                                          size_t k, const Style& style) {
  std::vector<std::string> lines;
  for (const Absence& a : gaps) {
    if (a.from == k) {
      lines.push_back(fmt::format("◌ {} not in this version (back in {})",
                                  part_label(report.timeline, a.flow, style),
                                  version_name(report, a.back)));
    } else if (a.back == k) {
      const uint32_t missing = a.versions;
      lines.push_back(fmt::format("◌ {} back, after {} version{} without it (since {})",
                                  part_label(report.timeline, a.flow, style), missing,
                                  missing == 1 ? "" : "s", version_name(report, a.from)));
    }
  }
  return lines;
}

static std::string header(const FrameInfo& f, const Style& style) {
  if (f.subject.empty()) return style.paint(escape_text(f.short_id), "33");
  return fmt::format("{} {}", style.paint(escape_text(f.short_id), "33"),
                     style.bold(escape_text(f.subject)));
}

// Each version's lines beside its commit's lines of git's graph: its first line on the commit's
// row, the next on the row after it, the rest with the padding git gives a commit's later lines.
static std::string beside_graph(const Report& report, const std::vector<std::string>& entries,
                                const std::vector<GraphLine>& graph) {
  std::unordered_map<std::string, size_t> frame_of;
  for (size_t i = 0; i < report.frames.size(); ++i)
    if (!report.frames[i].context) frame_of.emplace(report.frames[i].commit, i);
  std::string out;
  std::vector<std::string> pending;  // the current version's lines not printed yet
  std::string padding;
  auto row = [&](const std::string& graph, const std::string& line) {
    std::string text = graph + line;
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  };
  auto flush = [&] {
    for (const std::string& line : pending) row(padding, line);
    pending.clear();
  };
  for (const GraphLine& g : graph) {
    if (g.line == 0 || g.line == 1) flush();
    if (g.line == 0) {
      out += g.graph + "\n";
      continue;
    }
    if (g.line == 1) {
      auto it = frame_of.find(g.commit);
      std::string text = it != frame_of.end() ? entries[it->second] : g.commit.substr(0, 7) + "\n";
      size_t at = 0;
      for (size_t end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
        pending.push_back(text.substr(at, end - at));
    }
    padding = g.graph;
    std::string line = pending.empty() ? "" : pending.front();
    if (!pending.empty()) pending.erase(pending.begin());
    row(g.graph, line);
  }
  flush();
  return out;
}

std::string render_history(const Report& report, const HistoryOptions& options,
                           const Style& style) {
  size_t n = report.frames.size();
  std::vector<int32_t> analysed_index(n, -1);
  for (size_t k = 0; k < report.analysed.size(); ++k) analysed_index[report.analysed[k]] = int(k);
  std::vector<std::map<uint32_t, std::vector<const Event*>>> by_frame(report.keyframes.size());
  for (const Event& e : report.timeline.events) by_frame[e.frame][e.flow].push_back(&e);

  const Scale scale = report.scale();
  std::vector<int32_t> step_from(report.keyframes.size(), -1);  // in analysed frames
  for (size_t k = 0; k < report.analysed.size(); ++k) {
    int32_t from = report.frames[report.analysed[k]].step_from;
    if (from >= 0) step_from[k] = analysed_index[size_t(from)];
  }
  const std::vector<Absence> gaps_of = absences(report.timeline, step_from);
  std::vector<std::string> entries(n);  // each version's text
  std::vector<size_t> order;
  for (size_t step = 0; step < n; ++step) {
    size_t i = options.newest_first ? n - 1 - step : step;
    const FrameInfo& f = report.frames[i];
    if (f.context) continue;
    order.push_back(i);
    std::string& out = entries[i];
    int32_t k = analysed_index[i];
    // The step into this version, from its parent's version: none for the first version.
    bool has_step = k >= 0 && f.step_from >= 0;
    std::vector<const Event*> events;
    if (k >= 0)
      for (const auto& [flow, list] : by_frame[k]) events.insert(events.end(), list.begin(),
                                                                 list.end());
    std::string note;
    if (f.status.deleted()) {
      note = style.paint("file deleted", "31");
    } else if (!f.status.ok()) {
      note = fmt::format("{}: {}", style.paint(to_string(f.status.kind), "31"),
                         escape_text(f.status.reason));
    } else if (f.readded && has_step) {
      note = fmt::format("file added again: compared with its version in {}",
                         escape_text(report.frames[size_t(f.step_from)].short_id));
    } else if (f.shallow) {
      note = "shallow clone: the history is cut here";
    } else if (!has_step) {
      note = options.range_limited || f.base_unread
                 ? "oldest version in the range: no step into it was read"
                 : "first version";
    }
    if (f.merge && options.view == HistoryView::oneline) note = note.empty() ? "merge" : "merge; " + note;
    if (!f.renamed_from.empty()) {
      note +=
          (note.empty() ? "" : "; ") + fmt::format("renamed from {}", escape_text(f.renamed_from));
    }
    if (has_step && size_t(k) < report.timeline.restores.size() &&
        report.timeline.restores[size_t(k)] >= 0) {
      const FrameInfo& old = report.frames[report.analysed[size_t(report.timeline.restores[size_t(k)])]];
      note += (note.empty() ? "" : "; ") +
              fmt::format("restores the version of {}",
                          escape_text(old.short_id.empty() ? old.name : old.short_id));
    }

    if (options.view == HistoryView::oneline) {
      std::string what = has_step ? count_operations(events) : "";
      if (has_step) {
        size_t gone = 0, back = 0;
        for (const Absence& a : gaps_of) {
          gone += a.from == uint32_t(k);
          back += a.back == uint32_t(k);
        }
        if (gone > 0) what += fmt::format("{}{} missing", what.empty() ? "" : ", ", gone);
        if (back > 0) what += fmt::format("{}{} back", what.empty() ? "" : ", ", back);
      }
      if (has_step && what.empty()) what = "no part changed";
      if (!note.empty()) what = what.empty() ? note : note + "; " + what;
      out += fmt::format("{} {}\n", header(f, style), style.dim("(" + what + ")"));
      continue;
    }

    out += header(f, style) + "\n";
    if (f.merge) {  // as git log prints it: the parents shown, first parent first
      std::string merge = "    Merge:";
      for (uint32_t p : f.parents) merge += " " + escape_text(report.frames[p].short_id);
      out += style.dim(merge) + "\n";
    }
    if (!f.author.empty())  // files given with --no-index have none
      out += style.dim(fmt::format("    {}, {}", escape_text(f.author), f.date)) + "\n";
    if (!note.empty()) out += "    " + note + "\n";
    if (options.view == HistoryView::stat) {
      if (f.status.ok()) {
        std::string line = fmt::format("    {}, {}", format_count(f.components, "part", "parts"),
                                       format_count(f.polygons, "polygon", "polygons"));
        if (has_step) {
          const FrameInfo& prev = report.frames[size_t(f.step_from)];
          line = fmt::format("    parts {} → {} ({:+}), polygons {} → {} ({:+})",
                             format_count(prev.components), format_count(f.components),
                             int64_t(f.components) - int64_t(prev.components),
                             format_count(prev.polygons), format_count(f.polygons),
                             int64_t(f.polygons) - int64_t(prev.polygons));
        }
        out += line + "\n";
      }
      out += "\n";
      continue;
    }
    if (f.status.ok()) {
      out += fmt::format("    {}, {}\n", format_count(f.components, "part", "parts"),
                         format_count(f.polygons, "polygon", "polygons"));
    }
    if (has_step) {
      const std::vector<std::string> gaps = gap_lines(report, gaps_of, size_t(k), style);
      if (by_frame[k].empty() && gaps.empty()) out += "    no part changed\n";
      for (const std::string& line : describe_step(report.timeline, by_frame[k], scale, style))
        out += "    " + line + "\n";
      for (const std::string& line : gaps) out += "    " + line + "\n";
    }
    out += "\n";
  }
  if (options.graph == nullptr) {
    std::string all;
    for (size_t i : order) all += entries[i];
    return all;
  }
  return beside_graph(report, entries, *options.graph);
}

}  // namespace meshlog
