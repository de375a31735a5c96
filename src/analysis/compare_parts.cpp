// Beyond the paper, which compares a matched pair by its PCA box alone (§5.1): registration and
// surface distance, so a turned part is not a move, a reshaped body says where it changed, and a
// re-export that only rounds coordinates is no change at all (issue 7).
//
// Choices:
// - The turn is reported about the old part's area centroid, and the move is how far that centre
//   went: a part turned in place has no move, a part carried along a circle has both.
// - Selection by overlap (the share of sampled surface that lies within reach of the other
//   version, both ways), not by mean distance: a part with one new boss is still best aligned
//   where the rest of it did not change, although the mean distance would pull it towards the
//   boss. When less than half overlaps (a part scaled about its centre, or remodelled), no turn,
//   and the centroid's shift only when the part's old and new boxes are mostly apart and the
//   shift explains the surface clearly better than staying put.
// - A turn or a move the overlap does not need (it stays within 3% without it) is dropped.
// - A part whose PCA box changed is first tried as scaled along the model's axes (see
//   scaled_motion): a stretched part did not turn, and its move is not its centroid's shift.
// - The same triangulation on both sides (vertex i is vertex i) is fitted from the vertices; when
//   that fit explains every vertex within the tolerance, no surface search is made at all, and
//   otherwise the vertices' moves bound the distance and give the changed faces.
// - Overlap ties (within 3%) go to the smaller motion, and a motion that moves no point of the
//   part by more than the tolerance is no motion: a symmetric part, or ICP's sub-tolerance drift
//   on a reshaped one, is not reported as turned or moved.
#include "analysis/compare_parts.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>
#include <optional>
#include <tuple>

#include "analysis/box_overlap.hpp"
#include "analysis/changed_regions.hpp"
#include "analysis/comparison_memo.hpp"
#include "util/hash.hpp"
#include "util/triangle_tree.hpp"

namespace meshlog {

namespace {

constexpr uint32_t kFitSamples = 200;     // area samples per side for ICP and the overlap score
constexpr uint32_t kCoarseSamples = 48;   // for ranking the 24 PCA candidates
constexpr uint32_t kVertexSamples = 4096; // vertices per side for the verdict's largest distance
constexpr int kIcpIterations = 15;
constexpr int kFineIterations = 5;  // of those, at most this many on all samples
constexpr size_t kRegionFaceBudget = 500000;  // faces per side beyond which no regions are made
constexpr size_t kMaxRegions = 16;

double triangle_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

// Deterministic area-weighted points on a surface: stratified over the cumulative area, with
// barycentric coordinates from two golden-ratio sequences.
// faces: the face of each sample.
std::vector<Vec3> area_samples(std::span<const Vec3> positions,
                               std::span<const std::array<uint32_t, 3>> triangles, uint32_t n,
                               std::vector<uint32_t>& faces) {
  std::vector<double> cumulative(triangles.size());
  double total = 0;
  for (size_t f = 0; f < triangles.size(); ++f) {
    const auto& t = triangles[f];
    total += triangle_area(positions[t[0]], positions[t[1]], positions[t[2]]);
    cumulative[f] = total;
  }
  std::vector<Vec3> out;
  if (!(total > 0)) return out;
  out.reserve(n);
  constexpr double kPhi1 = 0.7548776662466927, kPhi2 = 0.5698402909980532;  // plastic number
  for (uint32_t i = 0; i < n; ++i) {
    const double at = (i + 0.5) / n * total;
    const size_t f = std::min<size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), at) - cumulative.begin(),
        triangles.size() - 1);
    double u = std::fmod(0.5 + kPhi1 * i, 1.0), v = std::fmod(0.5 + kPhi2 * i, 1.0);
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    const auto& t = triangles[f];
    out.push_back(positions[t[0]] + u * (positions[t[1]] - positions[t[0]]) +
                  v * (positions[t[2]] - positions[t[0]]));
    faces.push_back(uint32_t(f));
  }
  return out;
}

size_t vertex_stride(size_t vertices) {
  return std::max<size_t>(1, (vertices + kVertexSamples - 1) / kVertexSamples);
}

std::vector<Vec3> vertex_samples(std::span<const Vec3> positions) {
  std::vector<Vec3> out;
  const size_t stride = vertex_stride(positions.size());
  for (size_t i = 0; i < positions.size(); i += stride) out.push_back(positions[i]);
  return out;
}

Vec3 extents_of(std::span<const Vec3> points, const Eigen::Matrix3d& rotation) {
  if (points.empty()) return Vec3::Zero();
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : points) {
    const Vec3 q = rotation * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  return hi - lo;
}

// One side of the pair, prepared once.
struct Side {
  std::vector<Vec3> positions;  // the old side: mapped through the model transform
  std::span<const std::array<uint32_t, 3>> triangles;
  Vec3 centroid = Vec3::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Vec3 extents = Vec3::Zero();  // PCA box side lengths along `axes`, longest first
  TriangleTree tree;
  std::vector<Vec3> samples;          // area samples
  std::vector<uint32_t> sample_faces;  // the face of each
  std::vector<Vec3> vertices;         // vertex samples: every vertex_stride()th position
};

// Which faces of one side the other side has too, corner for corner, in the same frame: a CAD
// re-export keeps every face an edit did not touch, and such a face lies on both surfaces, so it
// needs no search. `shared` (#F of the side) and `on_shared` (#V: a corner of a shared face).
struct SharedFaces {
  std::vector<uint8_t> shared;
  std::vector<uint8_t> on_shared;
};

Side make_side(std::vector<Vec3> positions, const PartSurface& surface, const Vec3& centroid,
               const Eigen::Matrix3d& axes, const Vec3& extents) {
  Side side;
  side.positions = std::move(positions);
  side.triangles = surface.triangles;
  side.centroid = centroid;
  side.axes = axes;
  side.extents = extents;
  side.tree = TriangleTree(side.positions, side.triangles);
  side.samples = area_samples(side.positions, side.triangles, kFitSamples, side.sample_faces);
  side.vertices = vertex_samples(side.positions);
  return side;
}

// A surface's triangles as canonical_triangle, and the faces in a total order of those: by a hash
// of the triangle's bits, then by the bits themselves. Two surfaces with the same triangles, in
// any order and from any corner, list them alike. Sorting (hash, face) pairs by the hash first
// settles nearly every comparison with one integer compare; the triangles themselves, 72 bytes
// compared coordinate by coordinate, were most of the cost of both uses below.
struct CanonicalOrder {
  std::vector<std::array<uint64_t, 9>> triangles;    // #F: the bits of canonical_triangle
  std::vector<std::pair<uint64_t, uint32_t>> order;  // (hash, face), sorted
};

CanonicalOrder canonical_order(std::span<const Vec3> positions,
                               std::span<const std::array<uint32_t, 3>> triangles) {
  const PartSurface surface{positions, triangles};
  CanonicalOrder out;
  out.triangles.resize(triangles.size());
  out.order.resize(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    out.triangles[t] = std::bit_cast<std::array<uint64_t, 9>>(canonical_triangle(surface, t));
    out.order[t] = {hash_bytes(out.triangles[t].data(), sizeof out.triangles[t]), uint32_t(t)};
  }
  std::sort(out.order.begin(), out.order.end(), [&](const auto& x, const auto& y) {
    return x.first != y.first ? x.first < y.first
                              : out.triangles[x.second] < out.triangles[y.second];
  });
  return out;
}

// -1, 0 or 1 as the k-th of a's order comes before, with or after the l-th of b's.
int compare_canonical(const CanonicalOrder& a, size_t k, const CanonicalOrder& b, size_t l) {
  const auto& [ha, fa] = a.order[k];
  const auto& [hb, fb] = b.order[l];
  if (ha != hb) return ha < hb ? -1 : 1;
  const auto& ta = a.triangles[fa];
  const auto& tb = b.triangles[fb];
  return ta < tb ? -1 : tb < ta ? 1 : 0;
}

// Both sides' shared faces at once: each side's canonical triangles sorted, then walked together
// (a face both sides have any number of times is shared on both).
std::pair<SharedFaces, SharedFaces> shared_faces(const Side& a, const Side& b) {
  const CanonicalOrder x = canonical_order(a.positions, a.triangles);
  const CanonicalOrder y = canonical_order(b.positions, b.triangles);
  std::pair<SharedFaces, SharedFaces> out;
  auto& [in_a, in_b] = out;
  in_a.shared.assign(a.triangles.size(), 0);
  in_b.shared.assign(b.triangles.size(), 0);
  const size_t nx = x.order.size(), ny = y.order.size();
  for (size_t i = 0, j = 0; i < nx && j < ny;) {
    const int c = compare_canonical(x, i, y, j);
    if (c < 0) {
      ++i;
    } else if (c > 0) {
      ++j;
    } else {
      const size_t key = i;  // this triangle, in x
      for (; i < nx && compare_canonical(x, key, x, i) == 0; ++i)
        in_a.shared[x.order[i].second] = 1;
      for (; j < ny && compare_canonical(x, key, y, j) == 0; ++j)
        in_b.shared[y.order[j].second] = 1;
    }
  }
  auto corners = [](const Side& side, SharedFaces& faces) {
    faces.on_shared.assign(side.positions.size(), 0);
    for (size_t t = 0; t < side.triangles.size(); ++t)
      if (faces.shared[t])
        for (uint32_t v : side.triangles[t]) faces.on_shared[v] = 1;
  };
  corners(a, in_a);
  corners(b, in_b);
  return out;
}

bool is_identity(const RigidMotion& m) {
  return m.rotation == Eigen::Matrix3d::Identity() && m.translation == Vec3::Zero();
}

RigidMotion inverse(const RigidMotion& m) {
  RigidMotion out;
  out.rotation = m.rotation.transpose();
  out.translation = -(out.rotation * m.translation);
  return out;
}

struct Score {
  double overlap = 0;  // share of samples within `reach` of the other surface, both ways
  double mean = 0;     // mean distance, each capped at `cap`, both ways
};

// The step through `samples` that visits about `limit` of them, evenly.
size_t sample_stride(const std::vector<Vec3>& samples, size_t limit) {
  const size_t n = std::min(limit, samples.size());
  return std::max<size_t>(1, samples.size() / std::max<size_t>(1, n));
}

Score score(const Side& from, const Side& to, const RigidMotion& motion, double reach, double cap,
            size_t limit) {
  const RigidMotion back = inverse(motion);
  size_t within = 0, count = 0;
  double sum = 0;
  auto run = [&](const std::vector<Vec3>& samples, const TriangleTree& tree, const RigidMotion& m) {
    const size_t stride = sample_stride(samples, limit);
    for (size_t i = 0; i < samples.size(); i += stride) {
      const double d = std::min(tree.closest(m.apply(samples[i]), cap).distance, cap);
      within += d <= reach;
      sum += d;
      ++count;
    }
  };
  run(from.samples, to.tree, motion);
  run(to.samples, from.tree, back);
  if (count == 0) return {};
  return {double(within) / double(count), sum / double(count)};
}

// Score::overlap alone, on about `limit` samples per side (all by default): whether a sample
// has surface within reach needs no closest point, only the first triangle found within reach.
// `forward` maps the old side onto the new one and `back` the new onto the old.
template <class Forward, class Back>
double overlap_mapped(const Side& from, const Side& to, const Forward& forward, const Back& back,
                      double reach, size_t limit) {
  size_t within = 0, count = 0;
  auto run = [&](const std::vector<Vec3>& samples, const TriangleTree& tree, const auto& map) {
    const size_t stride = sample_stride(samples, limit);
    TriangleTree::Cursor cursor;
    for (size_t i = 0; i < samples.size(); i += stride, ++count)
      within += tree.within(map(samples[i]), reach, cursor);
  };
  run(from.samples, to.tree, forward);
  run(to.samples, from.tree, back);
  return count == 0 ? 0 : double(within) / double(count);
}

double overlap(const Side& from, const Side& to, const RigidMotion& motion, double reach,
               size_t limit = std::numeric_limits<size_t>::max()) {
  const RigidMotion back = inverse(motion);
  return overlap_mapped(
      from, to, [&](const Vec3& p) { return motion.apply(p); },
      [&](const Vec3& p) { return back.apply(p); }, reach, limit);
}

struct Box {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
};

Box box_of(std::span<const Vec3> points) {
  Box box;
  for (const Vec3& p : points) {
    box.lo = box.lo.cwiseMin(p);
    box.hi = box.hi.cwiseMax(p);
  }
  return box;
}

// A part scaled or stretched along the model's axes (a size change): the map that takes the old
// box onto the new one, axis by axis, lays the old surface onto the new, where every rigid fit
// would turn or shift it to trade one end's overlap against the other's. Then the part did not
// turn. Scaled alike on every axis, it moved by its centroid's shift, the paper's measure (a
// uniform scale keeps the centroid). Stretched, it moved only along the axes where it kept its
// size or grew about a point outside its old box, there by how far the box's centre went: a
// stretch shifts the centroid of an uneven shape, and a part extruded from one face keeps that
// face. Nothing when the boxes differ by no more than the tolerance or the map leaves too much
// surface apart.
std::optional<RigidMotion> scaled_motion(const Side& from, const Side& to, const Box& old_box,
                                         const Box& new_box, double reach, double tolerance,
                                         double min_overlap) {
  const Vec3 old_size = old_box.hi - old_box.lo, new_size = new_box.hi - new_box.lo;
  Vec3 scale = Vec3::Ones(), shift = Vec3::Zero(), move = Vec3::Zero();
  bool stretched = false;
  double lowest = std::numeric_limits<double>::infinity(), highest = 0;
  const Vec3 centre_shift = 0.5 * (new_box.lo + new_box.hi - old_box.lo - old_box.hi);
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(new_size[k] - old_size[k]) > tolerance)) {
      shift[k] = centre_shift[k];
      if (std::abs(shift[k]) > tolerance) move[k] = shift[k];
      if (old_size[k] > tolerance) {
        lowest = std::min(lowest, 1.0);
        highest = std::max(highest, 1.0);
      }
      continue;
    }
    if (!(old_size[k] > tolerance) || !(new_size[k] > tolerance)) return std::nullopt;
    stretched = true;
    scale[k] = new_size[k] / old_size[k];
    shift[k] = new_box.lo[k] - scale[k] * old_box.lo[k];
    lowest = std::min(lowest, scale[k]);
    highest = std::max(highest, scale[k]);
    const double fixed = shift[k] / (1 - scale[k]);  // the point the stretch keeps in place
    if (fixed < old_box.lo[k] - tolerance || fixed > old_box.hi[k] + tolerance)
      move[k] = centre_shift[k];
  }
  if (!stretched) return std::nullopt;
  if ((highest - lowest) * old_size.maxCoeff() <= tolerance) move = to.centroid - from.centroid;
  const double shared = overlap_mapped(
      from, to, [&](const Vec3& p) { return Vec3(scale.cwiseProduct(p) + shift); },
      [&](const Vec3& p) { return Vec3((p - shift).cwiseQuotient(scale)); }, reach,
      std::numeric_limits<size_t>::max());
  if (shared < min_overlap) return std::nullopt;
  RigidMotion motion;
  motion.translation = move;
  return motion;
}

// Trimmed point-to-plane ICP from `start`, old samples against the new surface. The trimming
// distance starts at `reach_start` and shrinks to three times the median residual (not below
// `reach`), so a changed region stops pulling once the unchanged surface has locked in.
RigidMotion icp(const Side& from, const Side& to, RigidMotion motion, double reach,
                double reach_start, double radius, double tolerance) {
  double trim = reach_start;
  std::vector<double> residuals;
  // Each sample's closest triangle of the last iteration: the motion changes little from one to
  // the next, so it bounds the next search at once.
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> last_hit(from.samples.size(), kNone);
  // Coarse to fine: every fourth sample until the steps are within `reach`, then all of them.
  size_t stride = from.samples.size() >= 4 * kCoarseSamples ? 4 : 1;
  int fine = 0;  // iterations on all samples
  for (int iteration = 0; iteration < kIcpIterations; ++iteration) {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
    residuals.clear();
    size_t used = 0;
    for (size_t i = 0; i < from.samples.size(); i += stride) {
      const Vec3 p = motion.apply(from.samples[i]);
      const SurfaceHit hit = last_hit[i] == kNone ? to.tree.closest(p, trim)
                                                   : to.tree.closest(p, last_hit[i], trim);
      if (!std::isfinite(hit.distance)) continue;
      last_hit[i] = hit.triangle;
      residuals.push_back(hit.distance);
      Vec3 n = to.tree.normal(hit.triangle);
      if (n.isZero()) continue;
      const Vec3 local = p - to.centroid;
      Eigen::Matrix<double, 6, 1> row;
      row << local.cross(n), n;
      const double b = (hit.point - p).dot(n);
      normal += row * row.transpose();
      rhs += row * b;
      ++used;
    }
    if (used < 6) break;
    // Damping keeps directions the surface does not constrain (sliding along a plane) where they
    // are; the rotation rows are scaled by the part's radius to match the translation rows.
    const double damping = 1e-9 * normal.trace() + 1e-300;
    for (int k = 0; k < 3; ++k) normal(k, k) += damping * radius * radius;
    for (int k = 3; k < 6; ++k) normal(k, k) += damping;
    const Eigen::Matrix<double, 6, 1> x = normal.ldlt().solve(rhs);
    if (!x.allFinite()) break;
    const Vec3 omega = x.head<3>(), v = x.tail<3>();
    const double angle = omega.norm();
    const Eigen::Matrix3d turn =
        angle > 0 ? Eigen::AngleAxisd(angle, omega / angle).toRotationMatrix()
                  : Eigen::Matrix3d::Identity();
    motion.rotation = turn * motion.rotation;
    motion.translation = turn * (motion.translation - to.centroid) + to.centroid + v;
    // Re-orthonormalise against drift.
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(motion.rotation, Eigen::ComputeFullU | Eigen::ComputeFullV);
    motion.rotation = svd.matrixU() * svd.matrixV().transpose();
    std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
    trim = std::clamp(3 * residuals[residuals.size() / 2], reach, trim);
    const double step = angle * radius + v.norm();
    if (stride > 1) {
      if (step < reach || iteration + kFineIterations >= kIcpIterations) stride = 1;
      continue;
    }
    if (step < 0.01 * tolerance || ++fine >= kFineIterations) break;
  }
  return motion;
}

// The rotations that map one PCA frame onto another: every permutation of the axes with every
// sign, right-handed ones only (24) — but a permutation only where it pairs axes of about the
// same length (within 20%) for at least two of the three, since a part does not trade its
// longest side for its shortest by turning. The unpermuted frame is always a candidate; a part
// stretched past another axis's length is registered from the identity and its shift.
std::vector<Eigen::Matrix3d> frame_rotations(const Eigen::Matrix3d& from, const Vec3& from_extents,
                                             const Eigen::Matrix3d& to, const Vec3& to_extents) {
  auto alike = [](double a, double b) { return std::abs(a - b) <= 0.2 * std::max(a, b); };
  std::vector<Eigen::Matrix3d> out;
  int perm[3] = {0, 1, 2};
  do {
    const bool unpermuted = perm[0] == 0 && perm[1] == 1 && perm[2] == 2;
    int matching = 0;
    for (int k = 0; k < 3; ++k) matching += alike(from_extents[k], to_extents[perm[k]]);
    if (!unpermuted && matching < 2) continue;
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) s(perm[k], k) = (signs >> k & 1) ? -1 : 1;
      const Eigen::Matrix3d r = to * s * from.transpose();
      if (r.determinant() < 0) continue;  // a reflection, not a turn
      out.push_back(r);
    }
  } while (std::next_permutation(perm, perm + 3));
  return out;
}

// The least-squares rigid motion of equal-length point lists (Kabsch), or nothing useful when
// they are degenerate.
RigidMotion kabsch(std::span<const Vec3> from, std::span<const Vec3> to) {
  RigidMotion m;
  if (from.empty() || from.size() != to.size()) return m;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    a += from[i];
    b += to[i];
  }
  a /= double(from.size());
  b /= double(from.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < from.size(); ++i) h += (from[i] - a) * (to[i] - b).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1;
  m.rotation = svd.matrixV() * d * svd.matrixU().transpose();
  m.translation = b - m.rotation * a;
  return m;
}

// Vertex i is vertex i (the same triangulation): the largest distance between a moved old vertex
// and its new one, which bounds the distance of the two surfaces.
double largest_vertex_move(std::span<const Vec3> from, std::span<const Vec3> to,
                           const RigidMotion& motion) {
  double worst = 0;
  for (size_t v = 0; v < from.size(); ++v)
    worst = std::max(worst, (motion.apply(from[v]) - to[v]).norm());
  return worst;
}

// How far the motion moves the part at most: the centre's shift plus the turn at the radius.
double motion_size(const RigidMotion& m, const Vec3& centre, double radius) {
  const double angle = Eigen::AngleAxisd(m.rotation).angle();
  return (m.apply(centre) - centre).norm() + angle * radius;
}

// Calls `visit` with the side's area samples and vertex samples that do not lie on a face both
// sides share (`shared`, when the motion is the identity; else empty), until it returns false.
template <class Visit>
bool visit_points(const Side& side, const SharedFaces& shared, Visit&& visit) {
  for (size_t i = 0; i < side.samples.size(); ++i)
    if (shared.shared.empty() || !shared.shared[side.sample_faces[i]])
      if (!visit(side.samples[i])) return false;
  const size_t stride = vertex_stride(side.positions.size());
  for (size_t i = 0; i < side.vertices.size(); ++i)
    if (shared.on_shared.empty() || !shared.on_shared[i * stride])
      if (!visit(side.vertices[i])) return false;
  return true;
}

// The largest distance of any sample to the other surface, both ways (a sampled Hausdorff
// distance). A point within the largest distance found so far cannot raise it, and the tree says
// so without searching for its closest point; nor can a point on a face both sides share.
double largest_distance(const Side& from, const Side& to, const RigidMotion& motion,
                        const SharedFaces& shared_from, const SharedFaces& shared_to) {
  const RigidMotion back = inverse(motion);
  double worst = 0;
  auto run = [&worst](const Side& side, const TriangleTree& tree, const RigidMotion& m,
                      const SharedFaces& shared) {
    TriangleTree::Cursor cursor;
    visit_points(side, shared, [&](const Vec3& p) {
      const Vec3 q = m.apply(p);
      if (!tree.within(q, worst, cursor)) worst = std::max(worst, tree.closest(q).distance);
      return true;
    });
  };
  run(from, to.tree, motion, shared_from);
  run(to, from.tree, back, shared_to);
  return worst;
}

// The verdict of largest_distance without its value, which only `check` prints: whether every
// point it measures lies within `tolerance`. Stops at the first that does not and returns its
// distance (> tolerance, a lower bound of the largest); 0 when every point does.
double first_beyond(const Side& from, const Side& to, const RigidMotion& motion,
                    const SharedFaces& shared_from, const SharedFaces& shared_to,
                    double tolerance) {
  const RigidMotion back = inverse(motion);
  double beyond = 0;
  auto run = [&](const Side& side, const TriangleTree& tree, const RigidMotion& m,
                 const SharedFaces& shared) {
    TriangleTree::Cursor cursor;
    return visit_points(side, shared, [&](const Vec3& p) {
      const Vec3 q = m.apply(p);
      if (tree.within(q, tolerance, cursor)) return true;
      beyond = tree.closest(q).distance;
      return false;
    });
  };
  if (run(from, to.tree, motion, shared_from)) run(to, from.tree, back, shared_to);
  return beyond;
}

// The box, area-weighted centre and area (as area_added) of some faces of a surface, and their
// largest deviation when face_deviation (#F, how far each face lies from the other version) is
// given.
Region region_of_faces(const PartSurface& surface, const FaceRegion& faces,
                       const std::vector<double>* face_deviation = nullptr) {
  Region r;
  r.box_min = Vec3::Constant(std::numeric_limits<double>::infinity());
  r.box_max = -r.box_min;
  Vec3 weighted = Vec3::Zero();
  for (uint32_t f : faces.faces) {
    const auto& t = surface.triangles[f];
    const Vec3 &a = surface.positions[t[0]], &b = surface.positions[t[1]],
               &c = surface.positions[t[2]];
    const double area = triangle_area(a, b, c);
    for (const Vec3* v : {&a, &b, &c}) {
      r.box_min = r.box_min.cwiseMin(*v);
      r.box_max = r.box_max.cwiseMax(*v);
    }
    weighted += area * (a + b + c) / 3;
    r.area_added += area;
    if (face_deviation) r.max_deviation = std::max(r.max_deviation, (*face_deviation)[f]);
  }
  r.centroid = r.area_added > 0 ? Vec3(weighted / r.area_added) : Vec3((r.box_min + r.box_max) / 2);
  return r;
}

// The changed faces of `side` against `other`, as regions in the new frame. `motion` maps `side`
// into the new frame, `query` maps new-frame points into `other`'s frame.
// A face `shared` (when not empty) lies on the other surface and is not searched.
std::vector<Region> regions_of(const Side& side, const RigidMotion& motion, const Side& other,
                               const RigidMotion& query, double tolerance, bool added,
                               const SharedFaces& shared) {
  std::vector<Region> out;
  if (side.triangles.size() > kRegionFaceBudget) return out;
  // A face changed when a corner or its centre lies beyond the tolerance from the other version;
  // whether it does needs no closest point, only the first triangle found within reach.
  std::vector<Vec3> moved(side.positions.size());
  std::vector<uint8_t> off(side.positions.size(), 0);
  TriangleTree::Cursor cursor;
  auto beyond = [&](const Vec3& p) {
    return !other.tree.within(query.apply(p), tolerance, cursor);
  };
  for (size_t v = 0; v < moved.size(); ++v) {
    moved[v] = motion.apply(side.positions[v]);
    off[v] = (shared.on_shared.empty() || !shared.on_shared[v]) && beyond(moved[v]);
  }
  auto centre_of = [&](const std::array<uint32_t, 3>& t) {
    return Vec3((moved[t[0]] + moved[t[1]] + moved[t[2]]) / 3);
  };
  std::vector<uint8_t> changed(side.triangles.size(), 0);
  for (size_t f = 0; f < side.triangles.size(); ++f) {
    if (!shared.shared.empty() && shared.shared[f]) continue;
    const auto& t = side.triangles[f];
    changed[f] = off[t[0]] || off[t[1]] || off[t[2]] || beyond(centre_of(t));
  }
  const PartSurface surface{moved, side.triangles};
  // The region (numbered from 1) that last measured each corner: a corner is shared by about six
  // faces, and measuring it again cannot raise the region's largest deviation.
  std::vector<uint32_t> measured_in(side.positions.size(), 0);
  uint32_t region_number = 0;
  for (const FaceRegion& faces : changed_regions(surface, changed)) {
    Region r = region_of_faces(surface, faces);
    ++region_number;
    // The largest deviation of the region's corners and centres. Every changed face has a point
    // beyond the tolerance; a point within the largest found so far cannot raise it, and the
    // tree says so without a closest-point search.
    double worst = tolerance;
    auto measure = [&](const Vec3& p) {
      const Vec3 q = query.apply(p);
      if (!other.tree.within(q, worst, cursor))
        worst = std::max(worst, other.tree.closest(q).distance);
    };
    for (uint32_t f : faces.faces) {
      const auto& t = side.triangles[f];
      for (uint32_t v : t) {
        if (!off[v] || measured_in[v] == region_number) continue;
        measured_in[v] = region_number;
        measure(moved[v]);
      }
      measure(centre_of(t));
    }
    r.max_deviation = worst;
    if (!added) std::swap(r.area_added, r.area_removed);
    out.push_back(r);
  }
  return out;
}

// Added and removed regions that touch (boxes within `gap`) are one change: a boss that grew
// has its old top removed and its new top added at nearly the same place.
std::vector<Region> merge_regions(std::vector<Region> regions, double gap) {
  auto touch = [gap](const Region& a, const Region& b) {
    return ((a.box_min.array() - gap) <= b.box_max.array()).all() &&
           ((b.box_min.array() - gap) <= a.box_max.array()).all();
  };
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 0; i < regions.size() && !merged; ++i) {
      for (size_t j = i + 1; j < regions.size(); ++j) {
        if (!touch(regions[i], regions[j])) continue;
        Region& a = regions[i];
        const Region& b = regions[j];
        const double wa = a.area_added + a.area_removed, wb = b.area_added + b.area_removed;
        a.centroid = wa + wb > 0 ? Vec3((wa * a.centroid + wb * b.centroid) / (wa + wb))
                                 : Vec3((a.centroid + b.centroid) / 2);
        a.box_min = a.box_min.cwiseMin(b.box_min);
        a.box_max = a.box_max.cwiseMax(b.box_max);
        a.area_added += b.area_added;
        a.area_removed += b.area_removed;
        a.max_deviation = std::max(a.max_deviation, b.max_deviation);
        regions.erase(regions.begin() + ptrdiff_t(j));
        merged = true;
        break;
      }
    }
  }
  std::stable_sort(regions.begin(), regions.end(), [](const Region& a, const Region& b) {
    return a.area_added + a.area_removed > b.area_added + b.area_removed;
  });
  if (regions.size() > kMaxRegions) regions.resize(kMaxRegions);
  return regions;
}

// Below tolerance, no turn and no move: a turn that moves no point of the part (radius) by more
// than the tolerance, a shift of the centre within it.
RigidMotion below_tolerance_is_none(RigidMotion motion, const Vec3& centre, double radius,
                                    double tolerance) {
  const double angle = Eigen::AngleAxisd(motion.rotation).angle();
  if (angle * radius <= tolerance) {
    const Vec3 shift_of_centre = motion.apply(centre) - centre;
    motion.rotation.setIdentity();
    motion.translation = shift_of_centre;
  }
  if ((motion.apply(centre) - centre).norm() <= tolerance) {
    motion.translation = centre - motion.rotation * centre;
  }
  return motion;
}

// Regions of a pair with the same triangulation: vertex i is vertex i, so a face changed when one
// of its corners moved (after the motion) by more than the tolerance; no closest-point queries.
std::vector<Region> corresponding_regions(std::span<const Vec3> old_positions,
                                          const RigidMotion& motion, const PartSurface& after,
                                          double tolerance) {
  std::vector<Region> out;
  const size_t faces = after.triangles.size();
  std::vector<double> deviation(after.positions.size());
  for (size_t v = 0; v < deviation.size(); ++v)
    deviation[v] = (motion.apply(old_positions[v]) - after.positions[v]).norm();
  std::vector<uint8_t> changed(faces, 0);
  std::vector<double> face_deviation(faces, 0);
  for (size_t f = 0; f < faces; ++f) {
    const auto& t = after.triangles[f];
    face_deviation[f] = std::max({deviation[t[0]], deviation[t[1]], deviation[t[2]]});
    changed[f] = face_deviation[f] > tolerance;
  }
  for (const FaceRegion& faces_of : changed_regions(after, changed)) {
    Region r = region_of_faces(after, faces_of, &face_deviation);
    // The same faces before: what they covered is what was removed.
    for (uint32_t f : faces_of.faces) {
      const auto& t = after.triangles[f];
      r.area_removed += triangle_area(motion.apply(old_positions[t[0]]),
                                      motion.apply(old_positions[t[1]]),
                                      motion.apply(old_positions[t[2]]));
    }
    out.push_back(r);
  }
  return out;
}

PartComparison compare_descriptors(const Component& a, const Component& b, double tolerance) {
  PartComparison out;
  out.centre = a.centroid;
  RigidMotion m;
  m.translation = b.centroid - a.centroid;
  if (m.translation.norm() <= tolerance) m.translation.setZero();
  describe_motion(out, m);
  out.size_before = a.extents;
  out.size_after = b.extents;
  out.distance = (a.extents - b.extents).cwiseAbs().maxCoeff();
  out.same_shape = out.distance <= tolerance && a.polygons == b.polygons;
  if (a.polygons != b.polygons && out.distance <= tolerance) out.same_shape = true;
  return out;
}

// The same triangles, in any order and from any corner: a re-export that writes the facets of an
// unchanged part differently (common for STL) is the same surface, with nothing to register.
bool same_triangles(const PartSurface& a, const PartSurface& b) {
  if (a.triangles.size() != b.triangles.size()) return false;
  if (std::equal(a.positions.begin(), a.positions.end(), b.positions.begin(), b.positions.end()) &&
      std::equal(a.triangles.begin(), a.triangles.end(), b.triangles.begin()))
    return true;
  const CanonicalOrder x = canonical_order(a.positions, a.triangles);
  const CanonicalOrder y = canonical_order(b.positions, b.triangles);
  for (size_t k = 0; k < x.order.size(); ++k)
    if (x.order[k].first != y.order[k].first) return false;
  for (size_t k = 0; k < x.order.size(); ++k)
    if (compare_canonical(x, k, y, k) != 0) return false;
  return true;
}

}  // namespace

void describe_motion(PartComparison& out, const RigidMotion& motion) {
  out.motion = motion;
  out.translation = motion.apply(out.centre) - out.centre;
  const Eigen::AngleAxisd turn(motion.rotation);
  out.degrees = turn.angle() * 180 / M_PI;
  out.axis = turn.axis();
  if (out.degrees > 180) {
    out.degrees = 360 - out.degrees;
    out.axis = -out.axis;
  }
  if (out.degrees == 0) out.axis = Vec3::UnitZ();
  // At exactly 180° both axis signs are the same turn: the one whose first non-zero component is
  // positive, so equal turns print alike.
  if (std::abs(out.degrees - 180) < 1e-9) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(out.axis[k]) > 1e-9) {
        if (out.axis[k] < 0) out.axis = -out.axis;
        break;
      }
    }
  }
}

double shape_tolerance(double scale, double relative) {
  const double size = std::isfinite(scale) && scale > 0 ? scale : 0;
  const double r = std::isfinite(relative) && relative >= 0 ? relative : 0;
  return std::max(r * size, std::min(1e-3, 1e-2 * size));
}

static PartComparison compare_uncached(const PartSurface& before, const Component& old_part,
                                       const PartSurface& after, const Component& new_part,
                                       const CompareOptions& options, const Similarity& model) {
  const double tolerance = options.tolerance;
  const bool model_moved = !is_identity(model);
  auto map = [&](const Vec3& p) { return Vec3(model.scale * (model.rotation * p) + model.translation); };
  if (before.empty() || after.empty()) {
    Component mapped = old_part;
    mapped.centroid = map(old_part.centroid);
    mapped.extents = model.scale * old_part.extents;
    return compare_descriptors(mapped, new_part, tolerance);
  }

  PartComparison out;
  if (!model_moved && old_part.hash == new_part.hash && old_part.hash != 0 &&
      same_triangles(before, after)) {
    out.identical = true;
    out.centre = old_part.centroid;
    out.size_before = out.size_after = new_part.bounds_max - new_part.bounds_min;
    return out;
  }

  std::vector<Vec3> old_positions(before.positions.begin(), before.positions.end());
  for (Vec3& p : old_positions) p = map(p);
  const double diag = std::max((new_part.bounds_max - new_part.bounds_min).norm(),
                               model.scale * (old_part.bounds_max - old_part.bounds_min).norm());
  const double radius = std::max(0.5 * diag, tolerance);
  const bool same_mesh = before.triangles.size() == after.triangles.size() &&
                         before.positions.size() == after.positions.size() &&
                         std::equal(before.triangles.begin(), before.triangles.end(),
                                    after.triangles.begin());
  std::optional<RigidMotion> vertex_fit;  // same_mesh: the vertices' own rigid fit
  if (same_mesh) {
    // The same triangulation (vertex i is vertex i): a rigid motion is fitted exactly from the
    // vertices, and when it explains them all within the tolerance nothing else is needed, with
    // no surface search at all (the moved and turned parts of most edits).
    vertex_fit = kabsch(old_positions, after.positions);
    const RigidMotion& fit = *vertex_fit;
    const double worst = largest_vertex_move(old_positions, after.positions, fit);
    if (worst <= tolerance) {
      const Vec3 centre = map(old_part.centroid);
      out.centre = centre;
      describe_motion(out, below_tolerance_is_none(fit, centre, radius, tolerance));
      out.distance = worst;
      out.same_shape = true;
      out.size_before = extents_of(old_positions, out.motion.rotation);
      out.size_after = extents_of(after.positions, Eigen::Matrix3d::Identity());
      return out;
    }
  }
  const Side from = make_side(std::move(old_positions), before, map(old_part.centroid),
                              model.rotation * old_part.axes, model.scale * old_part.extents);
  const Side to = make_side(std::vector<Vec3>(after.positions.begin(), after.positions.end()), after,
                            new_part.centroid, new_part.axes, new_part.extents);
  out.centre = from.centroid;

  const double reach = std::max(2 * tolerance, 0.005 * diag);
  const double cap = std::max(0.25 * diag, reach);

  if (options.motion_only) {
    RigidMotion shift;
    shift.translation = to.centroid - from.centroid;
    std::vector<RigidMotion> starts = {RigidMotion{}, shift};
    for (const Eigen::Matrix3d& r : frame_rotations(from.axes, from.extents, to.axes, to.extents)) {
      RigidMotion m;
      m.rotation = r;
      m.translation = to.centroid - r * from.centroid;
      starts.push_back(m);
    }
    // Ranked by overlap on a few samples (mean distance breaks ties); the best two refined.
    std::vector<std::pair<Score, size_t>> ranked;
    for (size_t i = 0; i < starts.size(); ++i)
      ranked.push_back({score(from, to, starts[i], reach, cap, kCoarseSamples), i});
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) {
      return x.first.overlap != y.first.overlap ? x.first.overlap > y.first.overlap
                                                : x.first.mean < y.first.mean;
    });
    RigidMotion chosen_motion;
    double chosen_overlap = -1;
    for (size_t k = 0; k < std::min<size_t>(2, ranked.size()); ++k) {
      const RigidMotion refined = icp(from, to, starts[ranked[k].second], reach, cap, radius, tolerance);
      const double shared = overlap(from, to, refined, reach);
      if (shared > chosen_overlap) {
        chosen_overlap = shared;
        chosen_motion = refined;
      }
    }
    describe_motion(out, chosen_motion);
    out.same_shape = false;
    out.distance = std::numeric_limits<double>::infinity();
    return out;
  }

  // Candidates. The unrefined identity is the baseline every other motion must beat by more than
  // the tie margin; when it already lays nearly all surface within reach, nothing can, and the
  // search is skipped (the common case of a part edited in place).
  constexpr double kTie = 0.03;
  std::vector<RigidMotion> candidates;
  std::vector<double> overlaps;  // of each candidate, on every sample
  auto consider = [&](const RigidMotion& m) {
    candidates.push_back(m);
    overlaps.push_back(overlap(from, to, m, reach));
    return overlaps.back();
  };
  bool settled = consider(RigidMotion{}) >= 1 - kTie;
  const Box old_box = box_of(from.positions), new_box{new_part.bounds_min, new_part.bounds_max};
  // A scale changes the PCA box; a turn, which can map a box onto a box stretched (a cuboid
  // turned 90°), does not.
  std::optional<RigidMotion> scaled;
  if (!settled && (from.extents - to.extents).cwiseAbs().maxCoeff() > tolerance) {
    scaled = scaled_motion(from, to, old_box, new_box, reach, tolerance, 1 - kTie);
    settled = scaled.has_value();
  }
  size_t shift_index = 0;  // the unrefined centroid shift among the candidates (0: none)
  if (!settled) {
    RigidMotion shift;
    shift.translation = to.centroid - from.centroid;
    shift_index = candidates.size();
    // A part that only moved: nothing smaller than its shift can explain it as well.
    settled = consider(shift) >= 1 - kTie;
  }
  if (!settled && same_mesh) {
    // The same triangulation but not a rigid copy (the exact case returned above): the vertex
    // fit is the start, and ICP on the surface trims what was edited.
    consider(*vertex_fit);
    consider(icp(from, to, *vertex_fit, reach, cap, radius, tolerance));
    settled = true;
  }
  if (!settled) {
    // ICP from the identity, and from the shift when it overlaps at least as well. When one of
    // them lays nearly all surface within reach, no turn can beat it by the tie margin, and the
    // frame candidates are not tried.
    std::vector<RigidMotion> starts = {RigidMotion{}};
    if (overlaps[shift_index] >= overlaps[0]) starts.push_back(candidates[shift_index]);
    for (const RigidMotion& start : starts)
      settled = consider(icp(from, to, start, reach, cap, radius, tolerance)) >= 1 - kTie || settled;
  }
  if (!settled) {
    std::vector<RigidMotion> turns;
    for (const Eigen::Matrix3d& r : frame_rotations(from.axes, from.extents, to.axes, to.extents)) {
      // A frame candidate that hardly turns is the shift, refined above already.
      if (Eigen::AngleAxisd(r).angle() * radius <= reach) continue;
      RigidMotion m;
      m.rotation = r;
      m.translation = to.centroid - r * from.centroid;
      turns.push_back(m);
    }
    // Only a turn that overlaps better than the best motion so far can be a start (below); when
    // none does, their ranking by mean distance, a closest-point search per sample, is not needed.
    const double so_far = *std::max_element(overlaps.begin(), overlaps.end());
    if (std::none_of(turns.begin(), turns.end(), [&](const RigidMotion& m) {
          return overlap(from, to, m, reach, kCoarseSamples) > so_far;
        }))
      turns.clear();
    std::vector<RigidMotion> starts;
    std::vector<std::pair<Score, RigidMotion>> ranked;
    for (const RigidMotion& m : turns)
      ranked.push_back({score(from, to, m, reach, cap, kCoarseSamples), m});
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& a, const auto& b) { return a.first.mean < b.first.mean; });
    // The best frame candidates by mean distance, not far behind the best of them, and only
    // those that overlap better, unrefined, than the best motion refined so far: a turn has to
    // earn its place. A part reshaped in place needs no turned starts, and neither does a
    // round part remodelled (a redrawn bottle), whose every turn overlaps as little as staying.
    for (size_t i = 0; i < std::min<size_t>(3, ranked.size()); ++i) {
      if (i > 0 && ranked[i].first.mean > 2 * ranked[0].first.mean + reach) break;
      if (ranked[i].first.overlap <= so_far) continue;
      starts.push_back(ranked[i].second);
    }
    for (const RigidMotion& start : starts) consider(icp(from, to, start, reach, cap, radius, tolerance));
  }

  // Choose (see the file comment).
  double best_overlap = 0;
  for (double o : overlaps) best_overlap = std::max(best_overlap, o);
  size_t chosen = 0;
  if (best_overlap >= 0.5) {
    double chosen_size = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (overlaps[i] < best_overlap - kTie) continue;
      const double size = motion_size(candidates[i], from.centroid, radius);
      if (size < chosen_size) {
        chosen = i;
        chosen_size = size;
      }
    }
  } else if (shift_index > 0) {
    // Too little of the surface is shared for a turn to be evidence of anything (a part scaled
    // about its centre, or remodelled): no turn; the centroid's shift only when the part went
    // elsewhere (its old and new boxes mostly apart) and the shift explains the surface clearly
    // better than staying put. A part remodelled in place shifts its centroid without moving.
    const std::optional<double> boxes =
        box_overlap(old_box.lo, old_box.hi, new_box.lo, new_box.hi, tolerance);
    const bool apart = boxes && *boxes < 0.5;
    if (apart && score(from, to, candidates[shift_index], reach, cap, kFitSamples).mean <
                     0.8 * score(from, to, candidates[0], reach, cap, kFitSamples).mean)
      chosen = shift_index;
  }
  RigidMotion motion = candidates[chosen];
  if (best_overlap >= 0.5 && chosen != 0) {
    // Lock the moved surface in at the tolerance itself: trimmed at `reach` (half a percent of
    // the part), a remodelled neighbourhood still biases the fit by more than the tolerance, and
    // every face would then read as changed.
    motion = icp(from, to, motion, 2 * tolerance, reach, radius, tolerance);
  }
  if (best_overlap >= 0.5) {
    // A turn, or a move, that the fit does not need is drift, not an edit: without it the
    // surface overlaps as well (within the tie margin).
    const double kept = overlaps[chosen];
    const Vec3 centre_shift = motion.apply(from.centroid) - from.centroid;
    RigidMotion unturned;
    unturned.translation = centre_shift;
    if (!motion.rotation.isIdentity(0) &&
        overlap(from, to, unturned, reach) >= kept - kTie) {
      motion = unturned;
    }
    RigidMotion unmoved = motion;
    unmoved.translation = from.centroid - motion.rotation * from.centroid;
    if (centre_shift.norm() > 0 &&
        overlap(from, to, unmoved, reach) >= kept - kTie) {
      motion = unmoved;
    }
  }

  if (scaled) motion = *scaled;
  motion = below_tolerance_is_none(motion, from.centroid, radius, tolerance);
  describe_motion(out, motion);

  out.size_before = extents_of(from.positions, motion.rotation);
  out.size_after = extents_of(to.positions, Eigen::Matrix3d::Identity());
  if (same_mesh) {
    // Vertex i is vertex i: the vertices' own moves bound the distance of the surfaces.
    out.distance = largest_vertex_move(from.positions, after.positions, motion);
    out.same_shape = out.distance <= tolerance;
    if (!out.same_shape && options.regions)
      out.regions = merge_regions(corresponding_regions(from.positions, motion, after, tolerance), reach);
    return out;
  }
  SharedFaces shared_from, shared_to;
  if (is_identity(motion)) {
    std::tie(shared_from, shared_to) = shared_faces(from, to);
  }
  out.distance = options.exact_distance
                     ? largest_distance(from, to, motion, shared_from, shared_to)
                     : first_beyond(from, to, motion, shared_from, shared_to, tolerance);
  out.same_shape = out.distance <= tolerance;
  if (!out.same_shape && options.regions) {
    std::vector<Region> regions =
        regions_of(to, RigidMotion{}, from, inverse(motion), tolerance, true, shared_to);
    std::vector<Region> removed =
        regions_of(from, motion, to, RigidMotion{}, tolerance, false, shared_from);
    regions.insert(regions.end(), removed.begin(), removed.end());
    out.regions = merge_regions(std::move(regions), reach);
  }
  return out;
}

PartComparison compare_parts(const PartSurface& before, const Component& old_part,
                             const PartSurface& after, const Component& new_part,
                             const CompareOptions& options, const Similarity& model) {
  ComparisonMemo* memo = active_comparison_memo();
  std::optional<MemoKey> key;
  if (memo) key = memo_key(before, old_part, after, new_part, options, model);
  if (key)
    if (std::optional<PartComparison> known = memo->find(*key)) return std::move(*known);
  PartComparison out = compare_uncached(before, old_part, after, new_part, options, model);
  if (key) memo->insert(*key, after.content, out);
  return out;
}

}  // namespace meshlog
