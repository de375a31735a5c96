// Timeline: the flow matrix Φ of §5 (one row per tracked part) and the operations found on it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

enum class Op : uint8_t {
  added,
  deleted,
  duplicated,
  instanced,
  repeated_copy,
  translated,
  polycount_increased,
  polycount_decreased,
  size_increased,
  size_decreased,
  rotated,            // the part turned (about its own centre): rotation_axis, rotation_degrees
  reshaped,           // same box within tolerance, different surface: regions
  model_transformed,  // the whole model turned / scaled / shifted: flow 0, transform
};
inline constexpr int kOpCount = 13;

// The JSON spelling of an op: "added", "repeated_copy", ...
std::string_view op_name(Op op);

// One connected region of changed surface of a part (reshaped, size_*), in the new frame's
// coordinates.
struct Region {
  Vec3 box_min = Vec3::Zero();  // axis-aligned box of the changed faces
  Vec3 box_max = Vec3::Zero();
  Vec3 centroid = Vec3::Zero();  // area-weighted centre of the changed faces
  double area_added = 0;         // changed surface of the new version (what is there now)
  double area_removed = 0;       // changed surface of the old version (what is gone)
  double max_deviation = 0;      // largest distance of the changed surface from the other side
};

// A similarity transform x -> scale * rotation * x + translation.
struct Similarity {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double scale = 1;
  Vec3 translation = Vec3::Zero();
};

// Exactly the identity (the transform of a model that did not move as a whole).
inline bool is_identity(const Similarity& s) {
  return s.rotation.isIdentity(0) && s.scale == 1 && s.translation.isZero(0);
}

struct Event {
  uint32_t frame = 0;  // first frame where the change is visible (deleted: first frame without)
  Op op = Op::added;
  uint32_t flow = 0;                     // flow id
  Vec3 centroid = Vec3::Zero();          // in the frame where the part exists (deleted: before)
  Vec3 translation = Vec3::Zero();       // translated
  std::array<uint32_t, 2> polygons{};    // polycount_*: before, after
  std::array<double, 2> volume{};        // size_*: before, after
  int32_t template_flow = -1;            // duplicated, instanced, repeated_copy, translated
  Vec3 step = Vec3::Zero();              // repeated_copy: the translation T
  int32_t multiple = 0;                  // repeated_copy: this copy sits at multiple × T
  Vec3 rotation_axis = Vec3::UnitZ();    // rotated: unit axis (right-handed)
  double rotation_degrees = 0;           // rotated: angle about rotation_axis, in (0, 180]
  std::array<Vec3, 2> size{Vec3::Zero(), Vec3::Zero()};  // size_*, reshaped: box before, after
                                         // (registered frame: the model's axes for a part that
                                         // did not turn)
  std::vector<Region> regions;           // reshaped, size_*: largest first
  bool same_shape = false;               // polycount_*: the surface did not change otherwise
  Similarity transform;                  // model_transformed
};

// A flow is one row of Φ: one logical part tracked over the frames where it exists.
struct Flow {
  uint32_t id = 0;     // stable id, 1-based, in the row order of §5
  uint32_t group = 0;  // id of the flow this one was duplicated from (its own id if none)
  std::string name;    // source name, empty when the file has none
  std::vector<std::pair<uint32_t, uint32_t>> components;  // (frame, component), frame ascending
};

struct Timeline {
  std::vector<Flow> flows;                   // flows[k].id == k + 1
  std::vector<std::vector<uint32_t>> flow_of;  // [frame][component] -> flow id
  std::vector<Event> events;                 // sorted by frame, flow, op
  // [frame]: the earlier frame whose geometry this one equals (a revert), -1 when none; only set
  // when the frame differs from the one right before it.
  std::vector<int32_t> restores;
};

}  // namespace meshlog
