#include "render/render_timeline.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "analysis/compress_timeline.hpp"
#include "render/render_log.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

int terminal_width() {
  if (const char* c = std::getenv("COLUMNS")) {
    int w = std::atoi(c);
    if (w > 0) return w;
  }
  winsize ws{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 100;
}

namespace {

// What a cell shows, most telling first: a part's birth or death outranks a resize, which
// outranks a move.
enum Cell : uint8_t {
  absent, present, moved, turned, refined, coarsened, reshaped, resized, copied, added, deleted
};

Cell cell_for(Op op) {
  switch (op) {
    case Op::added: return added;
    case Op::deleted: return deleted;
    case Op::duplicated:
    case Op::instanced:
    case Op::repeated_copy: return copied;
    case Op::translated: return moved;
    case Op::polycount_increased: return refined;
    case Op::polycount_decreased: return coarsened;
    case Op::size_increased:
    case Op::size_decreased: return resized;
    case Op::rotated: return turned;
    case Op::reshaped: return reshaped;
    case Op::model_transformed: return present;
  }
  return present;
}

// The log's glyph of the operation a cell stands for (style.cpp's op_glyph: one table for both).
std::string glyph(Cell c, const Style& style) {
  auto of = [&](Op op) { return style.op(op_glyph(op), op); };
  switch (c) {
    case absent: return " ";
    case present: return style.dim("·");
    case moved: return of(Op::translated);
    case turned: return of(Op::rotated);
    case refined: return of(Op::polycount_increased);
    case coarsened: return of(Op::polycount_decreased);
    case reshaped: return of(Op::reshaped);
    case resized: return of(Op::size_increased);
    case copied: return of(Op::duplicated);
    case added: return of(Op::added);
    case deleted: return of(Op::deleted);
  }
  return "?";
}

// Display width of UTF-8 text without escape sequences: one column per code point.
size_t text_width(std::string_view s) {
  size_t w = 0;
  for (unsigned char c : s) w += (c & 0xc0) != 0x80;
  return w;
}

}  // namespace

std::string render_timeline(const Report& report, const TimelineViewOptions& options,
                            const Style& style) {
  const Timeline& t = report.timeline;
  uint32_t n = uint32_t(report.keyframes.size());
  if (n == 0) return "no readable version\n";
  CompressOptions copts;
  copts.fold_instances = copts.merge_disjoint = copts.merge_empty = options.compress;
  CompressedTimeline ct = compress_timeline(t, n, copts);

  // Column 0 is the first keyframe; then one column per (merged) step.
  size_t columns = ct.columns.size() + 1;
  std::vector<std::vector<Cell>> grid(ct.rows.size(), std::vector<Cell>(columns, absent));
  std::vector<uint32_t> column_end(columns, 0);  // the keyframe a column ends on
  for (size_t c = 0; c < ct.columns.size(); ++c) column_end[c + 1] = ct.columns[c].to;
  for (size_t r = 0; r < ct.rows.size(); ++r) {
    const Flow& flow = t.flows[ct.rows[r].flow - 1];
    for (size_t c = 0; c < columns; ++c) {
      bool here = std::any_of(flow.components.begin(), flow.components.end(),
                              [&](auto fc) { return fc.first == column_end[c]; });
      if (here) grid[r][c] = present;
    }
  }
  std::vector<bool> row_changed(ct.rows.size(), false);
  for (const PlacedEvent& pe : ct.events) {
    Cell& cell = grid[pe.row][pe.column + 1];
    cell = std::max(cell, cell_for(pe.event.op));
    row_changed[pe.row] = true;
  }

  // Rows: in compressed view, parts that never changed are summed up in one line.
  std::vector<size_t> shown;
  size_t unchanged = 0;
  for (size_t r = 0; r < ct.rows.size(); ++r) {
    if (options.compress && !row_changed[r]) {
      ++unchanged;
    } else {
      shown.push_back(r);
    }
  }
  std::vector<std::string> labels;
  size_t label_width = 0;
  for (size_t r : shown) {
    std::string plain = part_label(t, ct.rows[r].flow, Style{});
    if (!ct.rows[r].folded.empty()) plain += fmt::format(" +{} inst.", ct.rows[r].folded.size());
    if (text_width(plain) > 28) plain = plain.substr(0, 27) + "…";
    label_width = std::max(label_width, text_width(plain));
    labels.push_back(plain);
  }
  label_width = std::max<size_t>(label_width, 8);

  // Fit the width: each column takes two characters; the oldest fold behind a "«" marker.
  size_t room = size_t(std::max(options.width - int(label_width) - 3, 8)) / 2;
  size_t first = columns > room ? columns - room + 1 : 0;  // first column shown after the marker

  std::string out;
  std::string head(label_width + 1, ' ');
  if (first > 0) head += "« ";
  for (size_t c = first; c < columns; ++c) head += fmt::format("{:<2}", c % 10);
  out += style.dim(head) + "\n";
  for (size_t i = 0; i < shown.size(); ++i) {
    size_t r = shown[i];
    std::string line = style.flow(labels[i], ct.rows[r].flow);
    line += std::string(label_width + 1 - text_width(labels[i]), ' ');
    if (first > 0) line += style.dim("«") + " ";
    for (size_t c = first; c < columns; ++c) line += glyph(grid[r][c], style) + " ";
    out += line + "\n";
  }
  if (unchanged > 0) out += style.dim(fmt::format("({} parts unchanged throughout)", unchanged)) + "\n";

  out += "\n";
  if (first > 0) out += style.dim(fmt::format("« {} older columns folded\n", first));
  for (size_t c = first; c < columns; ++c) {
    uint32_t from = c == 0 ? 0 : ct.columns[c - 1].from + 1, to = column_end[c];
    const FrameInfo& a = report.frames[report.analysed[from]];
    const FrameInfo& b = report.frames[report.analysed[to]];
    std::string what = from == to ? b.name : fmt::format("{} … {}", a.name, b.name);
    if (!b.subject.empty()) what += "  " + b.subject;
    what = escape_text(what);
    // One line per column, cut to the terminal: the full subjects are in the log.
    size_t room_for_text = size_t(std::max(options.width - 5, 20));
    if (text_width(what) > room_for_text) {
      size_t keep = 0, w = 0;
      while (keep < what.size() && w + 1 < room_for_text) {
        if ((static_cast<unsigned char>(what[keep]) & 0xc0) != 0x80) ++w;
        ++keep;
      }
      while (keep < what.size() && (static_cast<unsigned char>(what[keep]) & 0xc0) == 0x80) ++keep;
      what = what.substr(0, keep) + "…";
    }
    out += fmt::format("{:>3}  {}\n", c, what);
  }
  out += fmt::format(
      "\n{} {} present  {} added  {} deleted  {} copied  {} moved  {} turned  {} resized  {} "
      "reshaped  {} refined  {} coarsened\n",
      style.dim("legend:"), glyph(present, style), glyph(added, style), glyph(deleted, style),
      glyph(copied, style), glyph(moved, style), glyph(turned, style), glyph(resized, style),
      glyph(reshaped, style), glyph(refined, style), glyph(coarsened, style));
  return out;
}

}  // namespace meshlog
