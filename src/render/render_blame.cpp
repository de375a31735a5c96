#include "render/render_blame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <set>

#include "render/json_writer.hpp"
#include "render/render_log.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

static bool is_copy(Op op) {
  return op == Op::duplicated || op == Op::instanced || op == Op::repeated_copy;
}

BlamedPart blame_flow(const Report& report, uint32_t id) {
  const Timeline& t = report.timeline;
  assert(id >= 1 && id <= t.flows.size() && !t.flows[id - 1].components.empty());
  const Flow& flow = t.flows[id - 1];
  uint32_t first = flow.components.front().first;
  BlamedPart p;
  p.flow = id;
  p.added_frame = report.analysed[first];
  int32_t changed = -1;
  for (const Event& e : t.events) {
    if (e.flow != id) continue;
    // At the first frame the events say how the part came (a duplicate's `translated` is its
    // offset from the template, not a move).
    if (e.frame == first) {
      if (is_copy(e.op) && p.added_op == Op::added) {
        p.added_op = e.op;
        p.template_flow = e.template_flow;
      }
      continue;
    }
    if (e.op == Op::added || e.op == Op::deleted || is_copy(e.op)) continue;
    if (int32_t(e.frame) > changed) {
      changed = int32_t(e.frame);
      p.changed_ops.clear();
    }
    if (int32_t(e.frame) == changed) p.changed_ops.push_back(e.op);
  }
  if (changed >= 0) {
    p.changed_frame = report.analysed[size_t(changed)];
    std::sort(p.changed_ops.begin(), p.changed_ops.end());
    p.changed_ops.erase(std::unique(p.changed_ops.begin(), p.changed_ops.end()),
                        p.changed_ops.end());
  }
  return p;
}

std::vector<BlamedPart> blame_parts(const Report& report) {
  assert(!report.keyframes.empty());
  const Timeline& t = report.timeline;
  size_t newest = report.keyframes.size() - 1;
  std::set<uint32_t> present(t.flow_of[newest].begin(), t.flow_of[newest].end());
  std::vector<BlamedPart> parts;
  for (uint32_t id : present) {
    if (id == 0 || id > t.flows.size() || t.flows[id - 1].components.empty()) continue;
    parts.push_back(blame_flow(report, id));
  }
  return parts;
}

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
