#include "render/render_html.hpp"

#include <fmt/format.h>

#include <cassert>
#include <map>
#include <tuple>

#include "analysis/compress_timeline.hpp"
#include "history/blame_parts.hpp"
#include "render/html_assets.hpp"
#include "render/json_writer.hpp"
#include "render/page_geometry.hpp"
#include "render/render_json.hpp"
#include "render/style.hpp"
#include "util/base64.hpp"

namespace meshlog {

namespace {

// Little-endian bytes of an array of unsigned numbers, `width` bytes each.
template <typename T>
std::string le_bytes(const std::vector<T>& values, int width) {
  std::string out;
  out.reserve(values.size() * size_t(width));
  for (T v : values)
    for (int b = 0; b < width; ++b) out += char((uint64_t(v) >> (8 * b)) & 0xff);
  return out;
}

void write_vec(JsonWriter& w, const Vec3& v, int exponent) {
  w.begin_array();
  for (int i = 0; i < 3; ++i) w.value(v[i], exponent);
  w.end_array();
}

std::string hex_colour(uint32_t rgb) {
  return fmt::format("#{:06x}", rgb);
}

// What the scripts need beside the log's JSON: the geometry, the rows of the compressed
// timeline, each part's blame and the colours. Lengths in the file's units, as in the log's JSON.
std::string page_data(const Report& report, const HtmlOptions& options) {
  const Timeline& t = report.timeline;
  const int e = report.scale().exponent;
  JsonWriter w;
  w.begin_object();
  w.key("title").value(options.title);
  w.key("diff").value(options.diff);
  w.key("compress").value(options.compress);
  w.key("up").value(options.z_up ? "z" : "y");
  w.key("keyframes").begin_array();
  for (uint32_t f : report.analysed) w.value(f);
  w.end_array();

  PageGeometry g = page_geometry(report, options.triangle_budget);
  w.key("triangles").value(g.triangles);
  w.key("source_triangles").value(g.source_triangles);
  w.key("decimated").value(g.decimated);
  w.key("surfaces").begin_array();
  for (const PageSurface& s : g.surfaces) {
    bool wide = s.positions.size() / 3 > 65535;  // indices past 16 bits
    w.begin_object();
    w.key("min");
    write_vec(w, s.min, e);
    w.key("size");
    write_vec(w, s.size, e);
    w.key("points").value(base64(le_bytes(s.positions, 2)));
    w.key("wide").value(wide);
    w.key("triangles").value(base64(le_bytes(s.triangles, wide ? 4 : 2)));
    w.end_object();
  }
  w.end_array();
  // parts[k][c]: the surface of component c of keyframe k and its centroid.
  w.key("parts").begin_array();
  for (size_t k = 0; k < report.keyframes.size(); ++k) {
    w.begin_array();
    for (size_t c = 0; c < g.parts[k].size(); ++c) {
      w.begin_object();
      w.key("surface").value(g.parts[k][c]);
      w.key("centroid");
      write_vec(w, report.keyframes[k].components[c].centroid, e);
      w.end_object();
    }
    w.end_array();
  }
  w.end_array();

  // Rows as --timeline draws them, one column per version: instances folded into their
  // template's row; `events` are indices into the log's events.
  CompressOptions copts;
  copts.fold_instances = options.compress;
  copts.merge_disjoint = copts.merge_empty = false;
  CompressedTimeline ct = compress_timeline(t, uint32_t(report.keyframes.size()), copts);
  std::map<std::tuple<uint32_t, uint32_t, Op>, size_t> event_index;
  for (size_t i = 0; i < t.events.size(); ++i)
    event_index.emplace(std::tuple(t.events[i].frame, t.events[i].flow, t.events[i].op), i);
  std::vector<std::vector<size_t>> row_events(ct.rows.size());
  for (const PlacedEvent& pe : ct.events) {
    auto it = event_index.find(std::tuple(pe.event.frame, pe.event.flow, pe.event.op));
    if (it != event_index.end()) row_events[pe.row].push_back(it->second);
  }
  w.key("rows").begin_array();
  for (size_t r = 0; r < ct.rows.size(); ++r) {
    w.begin_object();
    w.key("flow").value(ct.rows[r].flow);
    w.key("folded").begin_array();
    for (uint32_t f : ct.rows[r].folded) w.value(f);
    w.end_array();
    w.key("events").begin_array();
    for (size_t i : row_events[r]) w.value(uint64_t(i));
    w.end_array();
    w.end_object();
  }
  w.end_array();

  // Each part's blame (as `git meshlog blame` says it), by flow id.
  w.key("blame").begin_object();
  for (const Flow& flow : t.flows) {
    if (flow.components.empty()) continue;
    BlamedPart b = blame_flow(report, flow.id);
    w.key(std::to_string(flow.id)).begin_object();
    w.key("added").value(b.added_frame);
    w.key("op").value(op_name(b.added_op));
    w.key("template");
    if (b.template_flow < 0)
      w.null();
    else
      w.value(b.template_flow);
    w.key("changed");
    if (b.changed_frame)
      w.value(*b.changed_frame);
    else
      w.null();
    w.key("ops").begin_array();
    for (Op op : b.changed_ops) w.value(op_name(op));
    w.end_array();
    w.end_object();
  }
  w.end_object();

  w.key("colours").begin_object();
  w.key("flows").begin_array();
  for (uint32_t id = 0; id < 18; ++id) w.value(hex_colour(flow_rgb(id)));
  w.end_array();
  w.key("ops").begin_object();
  for (int op = 0; op < kOpCount; ++op) w.key(op_name(Op(op))).value(hex_colour(op_rgb(Op(op))));
  w.end_object();
  w.key("glyphs").begin_object();
  for (int op = 0; op < kOpCount; ++op) w.key(op_name(Op(op))).value(op_glyph(Op(op)));
  w.end_object();
  w.end_object();
  w.end_object();
  return w.str();
}

// Text for an HTML element's content: & < > escaped.
std::string html_text(std::string_view s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else
      out += c;
  }
  return out;
}

// JSON inside <script>: every '<' (only ever inside a string) as \u003c, so that no
// "</script>" or "<!--" in a subject or a name can end the element.
std::string script_safe(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

// `page` with its first "{{name}}" replaced by `text`.
void fill(std::string& page, std::string_view name, std::string_view text) {
  std::string mark = fmt::format("{{{{{}}}}}", name);
  size_t at = page.find(mark);
  assert(at != std::string::npos);
  page.replace(at, mark.size(), text);
}

}  // namespace

std::string render_html(const Report& report, const HtmlOptions& options) {
  std::string page(html_asset("page.html"));
  std::string data =
      "{\"log\":" + render_json(report) + ",\"page\":" + page_data(report, options) + "}";
  std::string scripts;
  for (const char* name : {"viewer.js", "timeline.js", "page.js"})
    scripts += std::string(html_asset(name)) + "\n";
  // From the end of the template back, so that no filled-in text is searched for a mark.
  fill(page, "script", scripts);
  fill(page, "data", script_safe(data));
  fill(page, "style", html_asset("page.css"));
  fill(page, "title", html_text(options.title.empty() ? "git meshlog" : options.title));
  return page;
}

}  // namespace meshlog
