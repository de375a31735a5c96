// TriangleTree: a bounding-volume hierarchy over the triangles of one surface, answering "the
// closest point of the surface to a query point". compare_parts measures how far one version of
// a part lies from the other with it; distances to a cloud of samples would overestimate by the
// sample spacing, which on the large thin triangles of CAD exports is far above any tolerance.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "io/mesh.hpp"

namespace meshlog {

struct SurfaceHit {
  double distance = std::numeric_limits<double>::infinity();  // to `point`; inf when none found
  uint32_t triangle = 0;                                       // index into the input triangles
  Vec3 point = Vec3::Zero();                                   // closest point on that triangle
};

// The closest point of triangle (a, b, c) to p (Ericson, "Real-Time Collision Detection", 5.1.5);
// a degenerate triangle gives the closest point of its edges.
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

class TriangleTree {
 public:
  TriangleTree() = default;

  // positions: #V points; triangles: #F index triples, each < #V (the caller's own data, not
  // untrusted input: keyframes only hold checked parts). The tree copies what it needs.
  // Build: O(F log F), splits along the longest axis of the triangle centres where a binned
  // surface-area heuristic puts them (the median where it cannot, or too deep), 4 per leaf.
  TriangleTree(std::span<const Vec3> positions, std::span<const std::array<uint32_t, 3>> triangles);

  bool empty() const { return triangles_.empty(); }

  // The closest surface point to `query` within `max_distance` (a hit with infinite distance when
  // there is none or the tree is empty). Branch and bound over the boxes.
  SurfaceHit closest(const Vec3& query,
                     double max_distance = std::numeric_limits<double>::infinity()) const;

  // closest(query, max_distance) started from a guess: `hint`, an input triangle likely near the
  // query (the closest one of a nearby query), bounds the search by its own distance at once.
  // The same answer as closest() up to ties between equally close triangles.
  SurfaceHit closest(const Vec3& query, uint32_t hint, double max_distance) const;

  // Whether some surface point lies within `distance` of `query` (inclusive): stops at the first
  // triangle found, so it is far cheaper than closest() where the answer is mostly yes.
  bool within(const Vec3& query, double distance) const;

  // Where the last within() calls of a run of nearby queries found their triangles: queries made
  // in mesh or sample order land near each other, so one of those triangles answers most of them
  // on its own, without a search. Starts empty; only meaningful with the tree that filled it.
  // Two, not one: a walk over a mesh's vertices alternates between neighbouring faces (prusa's
  // history: 4% fewer instructions; four slots cost the wine rack more than they save).
  struct Cursor {
    std::array<uint32_t, 2> slots{kNoSlot, kNoSlot};  // most recent first
  };
  static constexpr uint32_t kNoSlot = std::numeric_limits<uint32_t>::max();

  // within(query, distance), trying the cursor's triangle first; the same answer.
  bool within(const Vec3& query, double distance, Cursor& cursor) const;

  // The unit normal of a triangle (zero for a degenerate one).
  Vec3 normal(uint32_t triangle) const;

 private:
  struct Node {      // of the binary tree the build makes
    Vec3 lo, hi;     // bounds of the node's triangles
    uint32_t a = 0;  // leaf: first slot in order_; inner: index of the left child
    uint32_t b = 0;  // leaf: number of triangles; inner: index of the right child
    bool leaf = false;
  };
  // The tree that is searched: the binary tree with every other level folded in, so that a node
  // holds up to four children and tests their boxes together, two at a time.
  struct Wide {
    Wide();
    double lo[3][4], hi[3][4];  // the children's boxes, by axis then child; none: empty boxes
    uint32_t ref[4] = {};       // a leaf child: its first slot; an inner one: its Wide index
    uint32_t count[4] = {};     // a leaf child: its triangles; an inner one: 0
    uint32_t children = 0;
  };
  uint32_t build(uint32_t begin, uint32_t end, std::vector<Vec3>& centres, int depth);
  // Above this depth the heuristic splits, from it on the median (search()'s stack is sized so).
  static constexpr int kMaxSahDepth = 40;
  uint32_t fold(uint32_t node);
  void add_child(uint32_t wide, uint32_t node);
  static void child_distances(const Wide& node, const Vec3& query, double* out);
  double plane_bound(const Vec3& p, uint32_t slot) const;
  template <typename Leaf>
  void search(const Vec3& query, const double& limit, Leaf&& leaf) const;

  std::vector<std::array<Vec3, 3>> triangles_;  // corners, by slot (leaf order)
  std::vector<std::array<Vec3, 2>> boxes_;      // each triangle's own box, by slot
  std::vector<std::array<double, 4>> planes_;   // unit normal and slack, by slot (zero: none)
  std::vector<uint32_t> order_;    // slot -> input triangle index
  std::vector<uint32_t> slot_of_;  // input triangle index -> slot
  std::vector<Node> nodes_;        // only while building
  std::vector<Wide> wide_;         // [0] is the root
  Vec3 root_lo_ = Vec3::Zero(), root_hi_ = Vec3::Zero();
};

}  // namespace meshlog
