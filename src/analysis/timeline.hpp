// Timeline: the flow matrix Φ of §5 (one row per tracked part) and the operations found on it.
#pragma once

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
};
inline constexpr int kOpCount = 10;

// The JSON spelling of an op: "added", "repeated_copy", ...
std::string_view op_name(Op op);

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
};

}  // namespace meshlog
