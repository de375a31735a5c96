#include "analysis/comparison_memo.hpp"

#include <cmath>

#include "util/byte_wire.hpp"
#include "util/hash.hpp"

namespace meshlog {

// Inside ComparisonWire, `put` is its own: byte_wire's is meshlog::put.
void ComparisonWire::put(std::string& out, const PartComparison& c) {
  meshlog::put<uint8_t>(out, c.identical);
  put_doubles(out, c.motion.rotation);
  put_doubles(out, c.motion.translation);
  put_doubles(out, c.centre);
  put_doubles(out, c.translation);
  put_doubles(out, c.axis);
  meshlog::put<double>(out, c.degrees);
  meshlog::put<double>(out, c.distance);
  meshlog::put<uint8_t>(out, c.same_shape);
  put_doubles(out, c.size_before);
  put_doubles(out, c.size_after);
  meshlog::put<uint64_t>(out, c.regions.size());
  for (const Region& r : c.regions) {
    put_doubles(out, r.box_min);
    put_doubles(out, r.box_max);
    put_doubles(out, r.centroid);
    meshlog::put<double>(out, r.area_added);
    meshlog::put<double>(out, r.area_removed);
    meshlog::put<double>(out, r.max_deviation);
  }
}

PartComparison ComparisonWire::get(NumberReader& r) {
  PartComparison c;
  c.identical = r.get<uint8_t>() != 0;
  c.motion.rotation = r.doubles<Eigen::Matrix3d>();
  c.motion.translation = r.doubles<Vec3>();
  c.centre = r.doubles<Vec3>();
  c.translation = r.doubles<Vec3>();
  c.axis = r.doubles<Vec3>();
  c.degrees = r.number();
  c.distance = r.number();
  c.same_shape = r.get<uint8_t>() != 0;
  c.size_before = r.doubles<Vec3>();
  c.size_after = r.doubles<Vec3>();
  const uint64_t regions = r.count(12 * 8);
  c.regions.resize(regions);
  for (Region& region : c.regions) {
    region.box_min = r.doubles<Vec3>();
    region.box_max = r.doubles<Vec3>();
    region.centroid = r.doubles<Vec3>();
    region.area_added = r.number();
    region.area_removed = r.number();
    region.max_deviation = r.number();
  }
  return c;
}

namespace {

// Every field of a part compare_parts may read, in a fixed order.
void put_component(std::string& out, const Component& c) {
  put<uint32_t>(out, c.polygons);
  put<double>(out, c.area);
  put_doubles(out, c.centroid);
  put_doubles(out, c.axes);
  put_doubles(out, c.extents);
  put_doubles(out, c.box_center);
  put<double>(out, c.volume);
  put_doubles(out, c.bounds_min);
  put_doubles(out, c.bounds_max);
  put<uint64_t>(out, c.hash);
}

}  // namespace

std::optional<MemoKey> memo_key(const PartSurface& before, const Component& old_part,
                                const PartSurface& after, const Component& new_part,
                                const CompareOptions& options, const Similarity& model) {
  if (before.content == 0 || after.content == 0) return std::nullopt;
  thread_local std::string in;  // one buffer a thread, not an allocation a call
  in.clear();
  put<uint64_t>(in, before.content);
  put<uint64_t>(in, after.content);
  put_component(in, old_part);
  put_component(in, new_part);
  put<double>(in, options.tolerance);
  put<uint8_t>(in, options.regions);
  put<uint8_t>(in, options.motion_only);
  put<uint8_t>(in, options.exact_distance);
  put_doubles(in, model.rotation);
  put<double>(in, model.scale);
  put_doubles(in, model.translation);
  return memo_key_of(in);
}

}  // namespace meshlog
