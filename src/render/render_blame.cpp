#include "render/render_blame.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "render/json_writer.hpp"
#include "render/render_log.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

// "Alice <a@example.com>" -> "Alice".
static std::string author_name(const std::string& author) {
  size_t lt = author.find(" <");
  return lt == std::string::npos ? author : author.substr(0, lt);
}

static std::string commit_text(const FrameInfo& f, const Style& style) {
  std::string id = f.short_id.empty() ? f.name : f.short_id;
  return fmt::format("{} ({}, {})", style.paint(escape_text(id), "33"),
                     escape_text(author_name(f.author)), f.date.substr(0, 10));
}

// The log's words for a change.
static std::string change_word(Op op) {
  switch (op) {
    case Op::translated:
      return "moved";
    case Op::size_increased:
      return "grew";
    case Op::size_decreased:
      return "shrank";
    case Op::polycount_increased:
      return "refined";
    case Op::polycount_decreased:
      return "coarsened";
    case Op::rotated:
      return "turned";
    case Op::reshaped:
      return "reshaped";
    default:
      return std::string(op_name(op));
  }
}

static const char* copy_phrase(Op op) {
  switch (op) {
    case Op::duplicated:
      return "as a duplicate of";
    case Op::instanced:
      return "as an instance of";
    case Op::repeated_copy:
      return "as a repeated copy of";
    default:
      return "";
  }
}

std::string render_blame(const Report& report, const std::vector<BlamedPart>& parts,
                         const Style& style) {
  const Timeline& t = report.timeline;
  Style plain{false};
  size_t width = 0;
  for (const BlamedPart& p : parts) width = std::max(width, part_label(t, p.flow, plain).size());
  std::string out;
  for (const BlamedPart& p : parts) {
    // Pad by the uncoloured label, since escape sequences take no columns.
    size_t len = part_label(t, p.flow, plain).size();
    out += part_label(t, p.flow, style) + std::string(width - len + 2, ' ');
    out += "added " + commit_text(report.frames[p.added_frame], style);
    if (is_copy(p.added_op))
      out += fmt::format(" {} {}", copy_phrase(p.added_op),
                         part_label(t, uint32_t(p.template_flow), style));
    if (p.changed_frame) {
      out += "  last changed " + commit_text(report.frames[*p.changed_frame], style);
      std::string ops;
      for (Op op : p.changed_ops) ops += (ops.empty() ? " " : ", ") + style.op(change_word(op), op);
      out += ops;
    } else {
      out += "  never changed";
    }
    out += '\n';
  }
  return out;
}

static void write_commit(JsonWriter& w, const FrameInfo& f) {
  w.key("commit").value(f.commit);
  w.key("short").value(f.short_id);
  w.key("author").value(f.author);
  w.key("date").value(f.date);
  w.key("subject").value(f.subject);
}

std::string render_blame_json(const Report& report, const std::vector<BlamedPart>& parts) {
  const Timeline& t = report.timeline;
  const FrameInfo& newest = report.frames[report.analysed.back()];
  JsonWriter w;
  w.begin_object();
  w.key("schema").value("git-meshlog-blame/1");
  w.key("path").value(newest.path);
  w.key("commit").value(newest.commit);
  w.key("parts");
  w.begin_array();
  for (const BlamedPart& p : parts) {
    const Flow& flow = t.flows[p.flow - 1];
    w.begin_object();
    w.key("id").value(p.flow);
    w.key("name");
    if (flow.name.empty())
      w.null();
    else
      w.value(flow.name);
    w.key("group").value(flow.group);
    w.key("added");
    w.begin_object();
    write_commit(w, report.frames[p.added_frame]);
    w.key("op").value(op_name(p.added_op));
    w.key("template");
    if (p.template_flow > 0)
      w.value(int64_t(p.template_flow));
    else
      w.null();
    w.end_object();
    w.key("last_changed");
    if (p.changed_frame) {
      w.begin_object();
      write_commit(w, report.frames[*p.changed_frame]);
      w.key("ops");
      w.begin_array();
      for (Op op : p.changed_ops) w.value(op_name(op));
      w.end_array();
      w.end_object();
    } else {
      w.null();
    }
    w.end_object();
  }
  w.end_array();
  w.end_object();
  return w.str() + "\n";
}

}  // namespace meshlog
