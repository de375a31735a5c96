#include "render/render_json.hpp"

#include "render/json_writer.hpp"

namespace meshlog {

// Numbers in the file's units: a stored length is v · 2^exponent (Keyframe::unit_exponent), an
// area carries 2·exponent and a volume 3·exponent. Directions and rotations carry 0.
static void write_vec(JsonWriter& w, const Vec3& v, int exponent = 0) {
  w.begin_array();
  for (int i = 0; i < 3; ++i) w.value(v[i], exponent);
  w.end_array();
}

static void write_frames(JsonWriter& w, const Report& report) {
  // The frame (report index) whose geometry each frame restores, -1 for none.
  std::vector<int64_t> restores(report.frames.size(), -1);
  for (size_t k = 0; k < report.timeline.restores.size() && k < report.analysed.size(); ++k) {
    if (report.timeline.restores[k] >= 0)
      restores[report.analysed[k]] = report.analysed[size_t(report.timeline.restores[k])];
  }
  w.key("frames").begin_array();
  for (size_t i = 0; i < report.frames.size(); ++i) {
    const FrameInfo& f = report.frames[i];
    w.begin_object();
    w.key("index").value(uint64_t(i));
    w.key("name").value(f.name);
    w.key("status").value(to_string(f.status.kind));
    if (f.status.ok()) {
      w.key("format").value(f.format);
      if (!f.warning.empty()) w.key("warning").value(f.warning);
    } else {
      w.key("error").value(f.status.reason);
    }
    w.key("components").value(f.components);
    w.key("polygons").value(f.polygons);
    if (!f.commit.empty()) {
      w.key("commit").value(f.commit);
      w.key("blob");
      if (f.blob.empty()) w.null(); else w.value(f.blob);
      w.key("path").value(f.path);
      if (!f.renamed_from.empty()) w.key("renamed_from").value(f.renamed_from);
      w.key("author").value(f.author);
      w.key("date").value(f.date);
      w.key("subject").value(f.subject);
      if (f.status.deleted()) w.key("deleted").value(true);
      if (f.merge) w.key("merge").value(true);
      if (f.shallow) w.key("shallow").value(true);
      if (f.context) w.key("context").value(true);
    }
    w.key("parents").begin_array();
    for (uint32_t p : f.parents) w.value(uint64_t(p));
    w.end_array();
    // The frame the step into this one is computed against; null for none.
    w.key("step_from");
    if (f.step_from < 0) w.null(); else w.value(uint64_t(f.step_from));
    if (f.readded) w.key("readded").value(true);
    if (restores[i] >= 0) w.key("restores").value(uint64_t(restores[i]));
    w.end_object();
  }
  w.end_array();
}

static void write_flows(JsonWriter& w, const Report& report) {
  w.key("flows").begin_array();
  for (const Flow& flow : report.timeline.flows) {
    w.begin_object();
    w.key("id").value(flow.id);
    w.key("group").value(flow.group);
    w.key("name");
    if (flow.name.empty()) {
      w.null();
    } else {
      w.value(flow.name);
    }
    // §5.1's life-span: the first and the last frame the part is in.
    if (!flow.components.empty()) {
      w.key("life_span").begin_array();
      w.value(report.analysed[flow.components.front().first]);
      w.value(report.analysed[flow.components.back().first]);
      w.end_array();
    }
    w.key("components").begin_array();
    for (auto [frame, component] : flow.components) {
      w.begin_array();
      w.value(report.analysed[frame]);
      w.value(component);
      w.end_array();
    }
    w.end_array();
    w.end_object();
  }
  w.end_array();
}

static void write_regions(JsonWriter& w, const std::vector<Region>& regions, int e) {
  w.key("regions").begin_array();
  for (const Region& r : regions) {
    w.begin_object();
    w.key("box").begin_array();
    write_vec(w, r.box_min, e);
    write_vec(w, r.box_max, e);
    w.end_array();
    w.key("centroid");
    write_vec(w, r.centroid, e);
    w.key("area_added").value(r.area_added, 2 * e);
    w.key("area_removed").value(r.area_removed, 2 * e);
    w.key("max_deviation").value(r.max_deviation, e);
    w.end_object();
  }
  w.end_array();
}

static void write_size(JsonWriter& w, const Event& e, int exponent) {
  w.key("size").begin_array();
  write_vec(w, e.size[0], exponent);
  write_vec(w, e.size[1], exponent);
  w.end_array();
}

static void write_event(JsonWriter& w, const Report& report, const Event& e) {
  const int x = report.scale().exponent;
  w.begin_object();
  w.key("frame").value(report.analysed[e.frame]);
  w.key("op").value(op_name(e.op));
  w.key("flow");
  if (e.op == Op::model_transformed) {
    w.null();
  } else {
    w.value(e.flow);
  }
  w.key("centroid");
  write_vec(w, e.centroid, x);
  switch (e.op) {
    case Op::rotated:
      w.key("rotation").begin_object();
      w.key("axis");
      write_vec(w, e.rotation_axis);
      w.key("degrees").value(e.rotation_degrees);
      w.end_object();
      break;
    case Op::reshaped:
      write_size(w, e, x);
      write_regions(w, e.regions, x);
      break;
    case Op::model_transformed:
      w.key("transform").begin_object();
      w.key("rotation").begin_array();
      for (int r = 0; r < 3; ++r) write_vec(w, e.transform.rotation.row(r).transpose());
      w.end_array();
      w.key("scale").value(e.transform.scale);
      w.key("translation");
      write_vec(w, e.transform.translation, x);
      w.end_object();
      break;
    case Op::translated:
      w.key("translation");
      write_vec(w, e.translation, x);
      break;
    case Op::polycount_increased:
    case Op::polycount_decreased:
      w.key("polygons").begin_array();
      w.value(e.polygons[0]);
      w.value(e.polygons[1]);
      w.end_array();
      w.key("same_shape").value(e.same_shape);
      break;
    case Op::size_increased:
    case Op::size_decreased:
      w.key("volume").begin_array();
      w.value(e.volume[0], 3 * x);
      w.value(e.volume[1], 3 * x);
      w.end_array();
      write_size(w, e, x);
      write_regions(w, e.regions, x);
      break;
    case Op::repeated_copy:
      w.key("step");
      write_vec(w, e.step, x);
      w.key("multiple").value(e.multiple);
      break;
    default:
      break;
  }
  if (e.template_flow >= 0) w.key("template_flow").value(e.template_flow);
  w.end_object();
}

std::string render_json(const Report& report) {
  JsonWriter w;
  w.begin_object();
  w.key("schema").value("git-meshlog/1");
  write_frames(w, report);
  write_flows(w, report);
  w.key("events").begin_array();
  for (const Event& e : report.timeline.events) write_event(w, report, e);
  w.end_array();
  w.end_object();
  return w.str() + "\n";
}

}  // namespace meshlog
