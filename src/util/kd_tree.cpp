// Based on: Friedman, Bentley, Finkel 1977, "An Algorithm for Finding Best Matches in Logarithmic
// Expected Time" — median splits on the axis of widest spread, branch-and-bound search.
#include "util/kd_tree.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>

namespace meshlog {

// The implicit layout: the range [lo, hi) of slots is a subtree whose root is its middle slot;
// the left half holds points not above the root on its axis, the right half points not below.
// No child pointers are stored, so the tree costs one index and one byte per point.
KdTree::KdTree(std::vector<double> coordinates, uint32_t dimension) {
  assert(dimension >= 1 && dimension <= kMaxDimension);
  dimension_ = std::clamp<uint32_t>(dimension, 1, kMaxDimension);
  const size_t rows = coordinates.size() / dimension_;
  // An index is a uint32_t; more rows than that is a caller bug, not an input to survive.
  assert(rows <= std::numeric_limits<uint32_t>::max());
  for (double& x : coordinates) {
    if (!std::isfinite(x)) x = 0;
  }
  index_.resize(rows);
  for (size_t r = 0; r < rows; ++r) index_[r] = static_cast<uint32_t>(r);
  axis_.assign(rows, 0);
  build(0, static_cast<uint32_t>(rows), coordinates);
  points_.resize(rows * dimension_);
  for (size_t s = 0; s < rows; ++s) {
    std::copy_n(coordinates.begin() + static_cast<ptrdiff_t>(index_[s] * dimension_), dimension_,
                points_.begin() + static_cast<ptrdiff_t>(s * dimension_));
  }
}

void KdTree::build(uint32_t lo, uint32_t hi, const std::vector<double>& coordinates) {
  // Iterate on the larger half so the stack depth stays logarithmic whatever the data.
  while (hi - lo > 1) {
    uint32_t axis = 0;
    double widest = -1;
    for (uint32_t a = 0; a < dimension_; ++a) {
      double low = std::numeric_limits<double>::infinity();
      double high = -low;
      for (uint32_t s = lo; s < hi; ++s) {
        const double x = coordinates[size_t{index_[s]} * dimension_ + a];
        low = std::min(low, x);
        high = std::max(high, x);
      }
      if (high - low > widest) {
        widest = high - low;
        axis = a;
      }
    }
    const uint32_t mid = lo + (hi - lo) / 2;
    std::nth_element(index_.begin() + lo, index_.begin() + mid, index_.begin() + hi,
                     [&](uint32_t a, uint32_t b) {
                       return coordinates[size_t{a} * dimension_ + axis] <
                              coordinates[size_t{b} * dimension_ + axis];
                     });
    axis_[mid] = static_cast<uint8_t>(axis);
    if (mid - lo < hi - (mid + 1)) {
      build(lo, mid, coordinates);
      lo = mid + 1;
    } else {
      build(mid + 1, hi, coordinates);
      hi = mid;
    }
  }
}

struct KdTree::Search {
  const double* query;
  uint32_t k;
  double max_squared;
  // Max-heap on (squared distance, index): the front is the worst point kept so far.
  std::vector<std::pair<double, uint32_t>> heap;
};

void KdTree::search(uint32_t lo, uint32_t hi, Search& state) const {
  if (lo >= hi) return;
  const uint32_t mid = lo + (hi - lo) / 2;
  const double* point = &points_[size_t{mid} * dimension_];
  double squared = 0;
  for (uint32_t a = 0; a < dimension_; ++a) {
    const double d = point[a] - state.query[a];
    squared += d * d;
  }
  const std::pair<double, uint32_t> entry{squared, index_[mid]};
  if (squared <= state.max_squared) {
    if (state.heap.size() < state.k) {
      state.heap.push_back(entry);
      std::push_heap(state.heap.begin(), state.heap.end());
    } else if (entry < state.heap.front()) {
      std::pop_heap(state.heap.begin(), state.heap.end());
      state.heap.back() = entry;
      std::push_heap(state.heap.begin(), state.heap.end());
    }
  }
  if (hi - lo == 1) return;
  const uint32_t axis = axis_[mid];
  const double offset = state.query[axis] - point[axis];
  const bool left_first = offset <= 0;
  search(left_first ? lo : mid + 1, left_first ? mid : hi, state);
  // The far side can only help when the splitting plane is closer than the worst kept point.
  // Strictly closer once the heap is full: equal distances are not worth a visit, which keeps a
  // query into a pile of coincident points from walking the whole pile.
  const double plane = offset * offset;
  const bool full = state.heap.size() >= state.k;
  if (plane <= state.max_squared && (!full || plane < state.heap.front().first)) {
    search(left_first ? mid + 1 : lo, left_first ? hi : mid, state);
  }
}

std::vector<Neighbor> KdTree::nearest(std::span<const double> query, uint32_t k,
                                      double max_distance) const {
  assert(query.size() == dimension_);
  if (k == 0 || index_.empty() || query.size() != dimension_ || !(max_distance >= 0)) return {};
  double q[kMaxDimension];
  for (uint32_t a = 0; a < dimension_; ++a) q[a] = std::isfinite(query[a]) ? query[a] : 0;
  Search state{q, std::min<uint32_t>(k, size()), max_distance * max_distance, {}};
  state.heap.reserve(state.k);
  search(0, size(), state);
  std::sort(state.heap.begin(), state.heap.end());
  std::vector<Neighbor> result;
  result.reserve(state.heap.size());
  for (const auto& [squared, index] : state.heap) result.push_back({index, std::sqrt(squared)});
  return result;
}

}  // namespace meshlog
