// KdTree: a static k-d tree over points of a small dimension, answering "the k nearest points
// within a radius". correspond uses it to find candidate pairs without comparing every part with
// every other one.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace meshlog {

struct Neighbor {
  uint32_t index = 0;   // row of the point in the coordinates the tree was built from
  double distance = 0;  // Euclidean distance to the query
};

class KdTree {
 public:
  static constexpr uint32_t kMaxDimension = 8;

  KdTree() = default;

  // coordinates: #P by `dimension` values, row-major (point r is coordinates[r*dim .. r*dim+dim)).
  //   1 <= dimension <= kMaxDimension; coordinates.size() a multiple of dimension (a trailing
  //   partial row is ignored). Non-finite coordinates are stored as 0 so the tree's ordering
  //   stays well defined on untrusted input. Build is O(P log P) expected.
  KdTree(std::vector<double> coordinates, uint32_t dimension);

  uint32_t size() const { return static_cast<uint32_t>(index_.size()); }
  uint32_t dimension() const { return dimension_; }

  // Up to k points at distance <= max_distance from `query` (dimension() values), nearest
  // first; equal distances are ordered by index. When more than k points tie at the k-th
  // distance, which of them are kept is deterministic but unspecified (pruning ties keeps a
  // query over thousands of coincident points cheap).
  std::vector<Neighbor> nearest(
      std::span<const double> query, uint32_t k,
      double max_distance = std::numeric_limits<double>::infinity()) const;

  // The points within `radius` of `query`, nearest first, at most `limit` of them (so a query
  // into a dense cluster cannot return the whole tree).
  std::vector<Neighbor> within(std::span<const double> query, double radius, uint32_t limit) const {
    return nearest(query, limit, radius);
  }

 private:
  struct Search;
  void build(uint32_t lo, uint32_t hi, const std::vector<double>& coordinates);
  void search(uint32_t lo, uint32_t hi, Search& state) const;

  uint32_t dimension_ = 1;
  std::vector<double> points_;   // tree order: the node of slot s is points_[s*dim ..]
  std::vector<uint32_t> index_;  // slot -> original row
  std::vector<uint8_t> axis_;    // slot -> split axis of the node stored there
};

}  // namespace meshlog
