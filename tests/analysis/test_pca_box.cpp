#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "analysis/pca_box.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;

namespace {

PcaBox box_of(const Mesh& mesh) {
  return pca_box(mesh.positions, mesh.triangles);
}

bool close(const Vec3& a, const Vec3& b, double relative) {
  return (a - b).norm() <= relative * std::max(1.0, std::max(a.norm(), b.norm()));
}

void check_frame(const PcaBox& box) {
  CHECK((box.axes.transpose() * box.axes - Eigen::Matrix3d::Identity()).norm() < 1e-9);
  CHECK(box.axes.determinant() == Approx(1.0).margin(1e-9));
  CHECK(box.extents[0] >= box.extents[1] - 1e-12);
  CHECK(box.extents[1] >= box.extents[2] - 1e-12);
}

}  // namespace

TEST_CASE("pca_box: a 4x2x1 box has its own extents, volume and area", "[analysis]") {
  const Vec3 center(1, -2, 3);
  const PcaBox box = box_of(test::box(center, {2, 4, 1}));  // sides given out of order
  CHECK(close(box.extents, Vec3(4, 2, 1), 1e-12));
  CHECK(box.volume == Approx(8));
  CHECK(box.area == Approx(28));
  CHECK(close(box.centroid, center, 1e-12));
  CHECK(close(box.box_center, center, 1e-12));
  check_frame(box);
  // w runs along the box's y side, d along its z side.
  CHECK(std::abs(box.axes.col(0).y()) == Approx(1));
  CHECK(std::abs(box.axes.col(2).z()) == Approx(1));
}

TEST_CASE("pca_box: extents are invariant under rotation and translation", "[analysis]") {
  // Shapes cover every spectrum: distinct eigenvalues (4x2x1, flat 3x1), two equal (4x1x1 rod,
  // flat square), three equal (cube, sphere).
  const std::vector<std::pair<std::string, Mesh>> shapes = {
      {"box 4x2x1", test::box({0, 0, 0}, {4, 2, 1})},
      {"elongated 4x1x1", test::box({0, 0, 0}, {4, 1, 1})},
      {"cube", test::unit_cube()},
      {"flat rectangle 3x1", test::grid(3, 1, 6, 2)},
      {"flat square", test::grid(2, 2, 4, 4)},
      {"soup square", test::soup(test::grid(2, 2, 1, 1))},
      {"icosphere", test::icosphere({0, 0, 0}, 1, 2)},
  };
  for (const auto& [label, shape] : shapes) {
    INFO(label);
    const PcaBox reference = box_of(shape);
    check_frame(reference);
    for (uint64_t seed = 1; seed <= 6; ++seed) {
      const Eigen::Matrix3d rotation = test::random_rotation(seed);
      const Vec3 translation(10.0 * seed, -3.5 * seed, 0.25 * seed);
      const PcaBox moved = box_of(test::transform(shape, rotation, translation));
      INFO("seed " << seed);
      check_frame(moved);
      CHECK(close(moved.extents, reference.extents, 1e-6));
      CHECK(moved.volume == Approx(reference.volume).margin(1e-9));
      CHECK(moved.area == Approx(reference.area));
      CHECK(close(moved.centroid, rotation * reference.centroid + translation, 1e-9));
      CHECK(close(moved.box_center, rotation * reference.box_center + translation, 1e-6));
    }
  }
}

TEST_CASE("pca_box: degenerate spectra pick the smallest box", "[analysis]") {
  // A cube and a square have arbitrary PCA axes; the box must still be the tight one, not a
  // diagonal one (which would be sqrt(2) wider).
  const Eigen::Matrix3d rotation = test::random_rotation(42);
  const PcaBox cube = box_of(test::transform(test::box({0, 0, 0}, {2, 2, 2}), rotation));
  CHECK(close(cube.extents, Vec3(2, 2, 2), 1e-9));
  CHECK(cube.volume == Approx(8));
  const PcaBox square = box_of(test::transform(test::grid(2, 2, 3, 3), rotation));
  CHECK(close(square.extents, Vec3(2, 2, 0), 1e-9));
  const PcaBox rod = box_of(test::transform(test::box({0, 0, 0}, {1, 1, 4}), rotation));
  CHECK(close(rod.extents, Vec3(4, 1, 1), 1e-9));
}

TEST_CASE("pca_box: a locally refined rectangle keeps its centroid", "[analysis]") {
  // The rectangle [-1,1] x [-0.5,0.5]: the left half is a fine 8x8 grid, the right half two
  // triangles. The halves share only the corners of the seam, enough to be one part.
  Mesh mesh = test::transform(test::grid(1, 1, 8, 8), Eigen::Matrix3d::Identity(), {-0.5, 0, 0});
  test::append(mesh,
               test::transform(test::grid(1, 1, 1, 1), Eigen::Matrix3d::Identity(), {0.5, 0, 0}));
  Vec3 vertex_mean = Vec3::Zero();
  for (const Vec3& p : mesh.positions) vertex_mean += p;
  vertex_mean /= static_cast<double>(mesh.positions.size());
  REQUIRE(vertex_mean.x() < -0.3);  // the fixture really would bias a plain vertex mean
  const PcaBox box = box_of(mesh);
  CHECK(box.centroid.norm() < 1e-12);
  CHECK(close(box.extents, Vec3(2, 1, 0), 1e-12));
  CHECK(box.area == Approx(2));
}

TEST_CASE("pca_box: no points give an empty box", "[analysis]") {
  const PcaBox box = pca_box({}, {});
  CHECK(box.volume == 0);
  CHECK(box.extents == Vec3::Zero());
}
