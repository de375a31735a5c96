// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4.1 "PCA-aligned bounding boxes": PCA of
// the vertices weighted by the cumulative area of their faces, box C[v̄, w, h, d] along the
// principal axes.
#include "analysis/pca_box.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace meshlog {

namespace {

constexpr double kEqualEigen = 1e-9;  // relative: eigenvalues closer than this are degenerate

struct Spread {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 size() const { return hi - lo; }
};

// Min and max of the projections of the points (relative to `origin`) on the frame's columns.
Spread spread_along(std::span<const Vec3> positions, const Vec3& origin,
                    const Eigen::Matrix3d& frame) {
  Spread s;
  const Eigen::Matrix3d t = frame.transpose();
  for (const Vec3& p : positions) {
    const Vec3 q = t * (p - origin);
    s.lo = s.lo.cwiseMin(q);
    s.hi = s.hi.cwiseMax(q);
  }
  return s;
}

// Orthonormal right-handed frame whose first two columns are a and (b made orthogonal to a).
Eigen::Matrix3d frame_from(const Vec3& a, const Vec3& b) {
  Eigen::Matrix3d f;
  f.col(0) = a.normalized();
  f.col(1) = (b - b.dot(f.col(0)) * f.col(0)).normalized();
  f.col(2) = f.col(0).cross(f.col(1));
  return f;
}

// Three equal eigenvalues: any frame is principal. Candidates are frames spanned by pairs of the
// dominant face-normal directions (a cube's face normals give its own frame); the smallest box
// wins. Triangles are sampled by index, which does not depend on the rotation of the part.
Eigen::Matrix3d isotropic_frame(std::span<const Vec3> positions,
                                std::span<const std::array<uint32_t, 3>> triangles,
                                const Vec3& origin, const Eigen::Matrix3d& eigen_frame) {
  struct Cluster {
    Vec3 normal;
    double area;
  };
  constexpr size_t kSamples = 4096, kMaxClusters = 64, kTop = 6;
  std::vector<Cluster> clusters;
  const size_t stride = std::max<size_t>(1, triangles.size() / kSamples);
  for (size_t f = 0; f < triangles.size(); f += stride) {
    const auto& t = triangles[f];
    const Vec3 cross = (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]);
    const double norm = cross.norm();
    if (!(norm > 0)) continue;
    const Vec3 n = cross / norm;
    auto same = std::find_if(clusters.begin(), clusters.end(), [&](const Cluster& c) {
      return std::abs(c.normal.dot(n)) >= 1 - 1e-9;  // opposite faces share a direction
    });
    if (same != clusters.end())
      same->area += norm;
    else if (clusters.size() < kMaxClusters)
      clusters.push_back({n, norm});
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const Cluster& a, const Cluster& b) { return a.area > b.area; });
  if (clusters.size() > kTop) clusters.resize(kTop);

  Eigen::Matrix3d best = eigen_frame;
  double best_volume = spread_along(positions, origin, eigen_frame).size().prod();
  for (size_t i = 0; i < clusters.size(); ++i)
    for (size_t j = i + 1; j < clusters.size(); ++j) {
      if (std::abs(clusters[i].normal.dot(clusters[j].normal)) > 1 - 1e-6) continue;
      const Eigen::Matrix3d f = frame_from(clusters[i].normal, clusters[j].normal);
      const double volume = spread_along(positions, origin, f).size().prod();
      // A clearly smaller box only: equal boxes keep the earlier (heavier) candidate.
      if (volume < best_volume * (1 - 1e-9)) {
        best = f;
        best_volume = volume;
      }
    }
  return best;
}

// Two equal eigenvalues: the axis `unique` is fixed, the other two may turn freely in the plane
// spanned by b1, b2. Candidates are the dominant edge directions in that plane, folded modulo a
// quarter turn (a rectangle is the same for d and its perpendicular); the smallest rectangle wins.
Eigen::Matrix3d planar_frame(std::span<const Vec3> positions,
                             std::span<const std::array<uint32_t, 3>> triangles, const Vec3& origin,
                             const Vec3& unique, const Vec3& b1, const Vec3& b2) {
  constexpr int kBins = 1024;
  constexpr size_t kTop = 8;
  constexpr double kQuarter = std::numbers::pi / 2;
  std::vector<double> weight(kBins, 0), angle_sum(kBins, 0);
  for (const auto& t : triangles)
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = positions[t[(k + 1) % 3]] - positions[t[k]];
      const double x = e.dot(b1), y = e.dot(b2);
      const double length = std::hypot(x, y);
      if (!(length > 0)) continue;
      double a = std::fmod(std::atan2(y, x) + 2 * std::numbers::pi, kQuarter);
      if (!(a >= 0 && a < kQuarter)) a = 0;
      const int bin = std::min(kBins - 1, static_cast<int>(a / kQuarter * kBins));
      weight[bin] += length;
      angle_sum[bin] += length * a;
    }
  std::vector<int> bins;
  for (int b = 0; b < kBins; ++b)
    if (weight[b] > 0) bins.push_back(b);
  std::stable_sort(bins.begin(), bins.end(), [&](int a, int b) { return weight[a] > weight[b]; });
  if (bins.size() > kTop) bins.resize(kTop);

  const auto frame_at = [&](double a) {
    return frame_from(std::cos(a) * b1 + std::sin(a) * b2, -std::sin(a) * b1 + std::cos(a) * b2);
  };
  (void)unique;  // the frame's third column is ±unique by construction
  Eigen::Matrix3d best = frame_at(0);
  double best_area = spread_along(positions, origin, best).size().head<2>().prod();
  for (int b : bins) {
    const Eigen::Matrix3d f = frame_at(angle_sum[b] / weight[b]);
    const double area = spread_along(positions, origin, f).size().head<2>().prod();
    if (area < best_area * (1 - 1e-9)) {
      best = f;
      best_area = area;
    }
  }
  return best;
}

}  // namespace

PcaBox pca_box(std::span<const Vec3> positions,
               std::span<const std::array<uint32_t, 3>> triangles) {
  PcaBox box;
  if (positions.empty()) return box;

  std::vector<double> weight(positions.size(), 0);
  for (const auto& t : triangles) {
    const double a =
        0.5 * (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).norm();
    if (!std::isfinite(a)) continue;
    box.area += a;
    weight[t[0]] += a;
    if (t[1] != t[0]) weight[t[1]] += a;
    if (t[2] != t[0] && t[2] != t[1]) weight[t[2]] += a;
  }
  double total = 0;
  for (double w : weight) total += w;
  if (!(total > 0) || !(box.area > 0)) {  // no area at all: fall back to the plain vertex mean
    box.area = 0;
    std::fill(weight.begin(), weight.end(), 1.0);
    total = static_cast<double>(positions.size());
  }

  // Sums relative to the first point keep precision for parts far from the origin.
  const Vec3 base = positions[0];
  Vec3 shift = Vec3::Zero();
  for (size_t i = 0; i < positions.size(); ++i) shift += weight[i] * (positions[i] - base);
  box.centroid = base + shift / total;
  // The covariance is the exact second moment of the surface, triangle by triangle: with
  // corners d_i relative to the centroid, a triangle of area a adds a/12 (sum d_i d_i^T +
  // (sum d_i)(sum d_i)^T). Weighting the vertices by A_i instead would tilt the axes of a coarse
  // part (a box's 8 corners carry unequal area, depending on where the face diagonals run), and
  // the 4x2x1 box would not get extents (4, 2, 1). Both agree on a fine, even triangulation.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  if (box.area > 0) {
    for (const auto& t : triangles) {
      const Vec3 d0 = positions[t[0]] - box.centroid, d1 = positions[t[1]] - box.centroid,
                 d2 = positions[t[2]] - box.centroid;
      const double a = 0.5 * (d1 - d0).cross(d2 - d0).norm();
      if (!std::isfinite(a)) continue;
      const Vec3 sum = d0 + d1 + d2;
      covariance += (a / 12) * (d0 * d0.transpose() + d1 * d1.transpose() + d2 * d2.transpose() +
                                sum * sum.transpose());
    }
    total = box.area;
  } else {
    for (size_t i = 0; i < positions.size(); ++i) {
      const Vec3 d = positions[i] - box.centroid;
      covariance += d * d.transpose();
    }
  }
  covariance /= total;

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();
  if (solver.info() == Eigen::Success) {
    frame = solver.eigenvectors();  // eigenvalues ascending
    const Vec3 l = solver.eigenvalues();
    const double tolerance = kEqualEigen * l.cwiseAbs().maxCoeff();
    const bool eq01 = std::abs(l[1] - l[0]) <= tolerance;
    const bool eq12 = std::abs(l[2] - l[1]) <= tolerance;
    if (tolerance > 0 && eq01 && eq12)
      frame = isotropic_frame(positions, triangles, box.centroid, frame);
    else if (tolerance > 0 && eq01)
      frame = planar_frame(positions, triangles, box.centroid, frame.col(2), frame.col(0),
                           frame.col(1));
    else if (tolerance > 0 && eq12)
      frame = planar_frame(positions, triangles, box.centroid, frame.col(0), frame.col(1),
                           frame.col(2));
  }

  // Order the axes by extent, then fix the signs: each of w, h points to where its largest
  // coordinate is positive, d completes a right-handed basis.
  const Vec3 size = spread_along(positions, box.centroid, frame).size();
  std::array<int, 3> order = {0, 1, 2};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return size[a] > size[b]; });
  Eigen::Matrix3d axes;
  for (int k = 0; k < 2; ++k) {
    Vec3 axis = frame.col(order[k]);
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    axes.col(k) = axis[largest] < 0 ? Vec3(-axis) : axis;
  }
  axes.col(2) = axes.col(0).cross(axes.col(1));
  box.axes = axes;

  const Spread s = spread_along(positions, box.centroid, axes);
  box.extents = s.size();
  box.box_center = box.centroid + axes * ((s.lo + s.hi) / 2);
  box.volume = box.extents.prod();
  return box;
}

}  // namespace meshlog
