// part_copy: copies of a part under a quarter turn and a shift, and comparisons carried over to
// them, on parts whose copies are known by construction.
#include <algorithm>
#include <catch2/catch.hpp>

#include "analysis/comparison_memo.hpp"
#include "analysis/detect_operations.hpp"
#include "analysis/make_keyframe.hpp"
#include "analysis/part_copy.hpp"
#include "analysis/surface_pool.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

PartSurface surface_of(const Mesh& mesh) {
  return {mesh.positions, mesh.triangles, 0};
}

// An L of two boxes (no corner in common): no quarter turn or mirror maps it onto itself.
Mesh ell() {
  Mesh m = box({0, 0, 0}, {4, 2, 1});
  append(m, box({1.2, 1.4, 0}, {0.6, 0.8, 1}));
  return m;
}

// The same surface written otherwise: vertices in reverse order, triangles reversed, each from
// its second corner.
Mesh rewritten(const Mesh& mesh) {
  Mesh out = mesh;
  const uint32_t n = uint32_t(mesh.positions.size());
  for (uint32_t v = 0; v < n; ++v) out.positions[n - 1 - v] = mesh.positions[v];
  out.triangles.clear();
  for (auto it = mesh.triangles.rbegin(); it != mesh.triangles.rend(); ++it)
    out.triangles.push_back({n - 1 - (*it)[1], n - 1 - (*it)[2], n - 1 - (*it)[0]});
  return out;
}

const Eigen::Matrix3d kQuarterZ = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();

}  // namespace

TEST_CASE("quarter_turns: the 24 rotations that keep the axes, the identity first", "[analysis]") {
  const auto& turns = quarter_turns();
  CHECK(turns[0].isIdentity());
  for (size_t i = 0; i < turns.size(); ++i) {
    CHECK(turns[i].determinant() == Approx(1));
    CHECK((turns[i] * turns[i].transpose()).isIdentity());
    CHECK(turns[i].cwiseAbs().sum() == 3);  // one ±1 per row and column
    for (size_t j = 0; j < i; ++j) CHECK(!turns[i].isApprox(turns[j]));
  }
}

TEST_CASE("CopyTest: a turned and moved copy written otherwise is a copy; others are not",
          "[analysis]") {
  const Mesh original = ell();
  const CopyTest test(surface_of(original));
  const Vec3 shift(10, -3, 2);
  const Mesh copy = rewritten(transform(original, kQuarterZ, shift));
  CHECK(test.is_copy(surface_of(copy), kQuarterZ, shift, 1e-9));
  // The wrong turn, a shift off by more than eps, or another turn of the same shift: no.
  CHECK(!test.is_copy(surface_of(copy), Eigen::Matrix3d::Identity(), shift, 1e-9));
  CHECK(!test.is_copy(surface_of(copy), kQuarterZ, shift + Vec3(1e-6, 0, 0), 1e-9));
  CHECK(test.is_copy(surface_of(copy), kQuarterZ, shift + Vec3(1e-6, 0, 0), 1e-5));
  // A corner moved, or a mirror image (wound outward again): not copies.
  Mesh dented = copy;
  dented.positions[3] += Vec3(0, 0, 0.01);
  CHECK(!test.is_copy(surface_of(dented), kQuarterZ, shift, 1e-9));
  Mesh mirrored = transform(original, Eigen::Vector3d(-1, 1, 1).asDiagonal(), Vec3::Zero());
  for (auto& t : mirrored.triangles) std::swap(t[1], t[2]);
  CHECK(!test.is_copy(surface_of(mirrored), Eigen::Matrix3d::Identity(), Vec3::Zero(), 1e-9));
  // Another part with as many vertices and triangles: no.
  const Mesh other = box({0, 0, 0}, {1, 1, 1});
  CHECK(!CopyTest(surface_of(other))
             .is_copy(surface_of(box({0, 0, 0}, {1, 1, 1.1})), Eigen::Matrix3d::Identity(),
                      Vec3::Zero(), 1e-3));
}

TEST_CASE("CopyTest: vertices that all share one projection are still matched one by one",
          "[analysis]") {
  // A 9 x 9 plate turned across the direction of the sorted projections: its 100 vertices all
  // project alike, so every lookup is a long run and asks the k-d tree.
  const Eigen::Matrix3d across =
      Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), CopyTest::direction()).toRotationMatrix();
  const Mesh plate = transform(grid(9, 9, 9, 9), across);
  REQUIRE(plate.positions.size() == 100);
  const CopyTest test(surface_of(plate));
  const Vec3 shift(2, 3, 4);
  CHECK(test.is_copy(surface_of(rewritten(transform(plate, kQuarterZ, shift))), kQuarterZ, shift,
                     1e-9));
  // One vertex moved within the plate's plane (its projection unchanged): no longer a copy.
  Mesh moved = plate;
  moved.positions[37] += across * Vec3(0.3, 0, 0);
  CHECK(!test.is_copy(surface_of(moved), Eigen::Matrix3d::Identity(), Vec3::Zero(), 1e-6));
  // Two vertices on one: no.
  Mesh doubled = plate;
  doubled.positions[38] = doubled.positions[37];
  CHECK(!test.is_copy(surface_of(doubled), Eigen::Matrix3d::Identity(), Vec3::Zero(), 1e-6));
}

TEST_CASE("CopyTest: the same surface cut along other diagonals is a copy, a folded one is not",
          "[analysis]") {
  // A flat plate of 2 x 2 cells; the copy splits one cell along its other diagonal.
  const Mesh plate = grid(2, 2, 2, 2);
  Mesh resplit = plate;
  // Cell 0 is triangles 0 and 1: (a, b, c) and (a, c, d) around the quad a b c d, or however the
  // builder wound it; take the quad's four corners and split it along b-d instead.
  const auto t0 = plate.triangles[0], t1 = plate.triangles[1];
  std::vector<uint32_t> corners(t0.begin(), t0.end());
  for (uint32_t v : t1)
    if (std::find(corners.begin(), corners.end(), v) == corners.end()) corners.push_back(v);
  REQUIRE(corners.size() == 4);
  // The two corners the diagonal does not join are the ones only one triangle has.
  auto only_in = [](const std::array<uint32_t, 3>& t, const std::array<uint32_t, 3>& other) {
    for (uint32_t v : t)
      if (std::find(other.begin(), other.end(), v) == other.end()) return v;
    return t[0];
  };
  const uint32_t p = only_in(t0, t1), q = only_in(t1, t0);
  // The old diagonal's ends, in t0's winding after p.
  const size_t at = size_t(std::find(t0.begin(), t0.end(), p) - t0.begin());
  const uint32_t u = t0[(at + 1) % 3], w = t0[(at + 2) % 3];
  resplit.triangles[0] = {p, u, q};
  resplit.triangles[1] = {p, q, w};
  const CopyTest flat(surface_of(plate));
  CHECK(flat.is_copy(surface_of(resplit), Eigen::Matrix3d::Identity(), Vec3::Zero(), 1e-9));

  // The same cut once one corner of that cell is lifted: the two splits are different surfaces.
  Mesh lifted = plate, lifted_resplit = resplit;
  lifted.positions[u].z() += 0.1;
  lifted_resplit.positions[u].z() += 0.1;
  CHECK(!CopyTest(surface_of(lifted))
             .is_copy(surface_of(lifted_resplit), Eigen::Matrix3d::Identity(), Vec3::Zero(), 1e-3));
}

namespace {

PartComparison compare(const Mesh& before, const Mesh& after, double tolerance) {
  const Keyframe a = make_keyframe(before);
  const Keyframe b = make_keyframe(after);
  REQUIRE(a.components.size() == 1);
  REQUIRE(b.components.size() == 1);
  CompareOptions options;
  options.tolerance = tolerance;
  return compare_parts(a.surface(0), a.components[0], b.surface(0), b.components[0], options);
}

bool close(const Vec3& a, const Vec3& b, double within = 1e-7) {
  return (a - b).norm() <= within;
}

// One welded body of two boxes with corners in common, and the same body dented at one corner.
Mesh single_body() {
  Mesh body = box({0, 0, 0}, {4, 2, 1});
  append(body, box({1.5, 1.25, 0}, {1, 0.5, 1}));
  return body;
}

Mesh dented(Mesh body) {
  body.positions[0] += Vec3(-0.2, -0.1, 0);
  return body;
}

}  // namespace

TEST_CASE("moved_comparison: a pair turned and moved compares as the pair's comparison mapped",
          "[analysis]") {
  // A single body dented at one corner, turned by 10° about z and moved: a turn, a move, a
  // reshape with a region. Its copies under quarter turns and shifts, compared directly, must
  // give what moved_comparison makes of the original comparison.
  const Mesh before = single_body();
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(10 * M_PI / 180, Vec3::UnitZ()).toRotationMatrix();
  const Mesh after = transform(dented(before), turn, Vec3(0.5, 0.25, 0));
  const double tolerance = 1e-3;
  const PartComparison base = compare(before, after, tolerance);
  REQUIRE(!base.same_shape);
  REQUIRE(base.degrees > 5);
  REQUIRE(!base.regions.empty());
  for (size_t k : {size_t(0), size_t(3), size_t(11), size_t(23)}) {
    const Eigen::Matrix3d& r = quarter_turns()[k];
    const Vec3 shift(7, -2, 5);
    const PartComparison direct =
        compare(transform(before, r, shift), transform(after, r, shift), tolerance);
    const PartComparison mapped = moved_comparison(base, r, shift);
    CAPTURE(k);
    CHECK(close(mapped.centre, direct.centre));
    CHECK(close(mapped.translation, direct.translation, 1e-5));
    CHECK(mapped.degrees == Approx(direct.degrees).margin(1e-4));
    CHECK(close(mapped.axis, direct.axis, 1e-5));
    CHECK(close(mapped.motion.translation, direct.motion.translation, 1e-5));
    CHECK(mapped.motion.rotation.isApprox(direct.motion.rotation, 1e-6));
    CHECK(mapped.same_shape == direct.same_shape);
    CHECK(mapped.distance == Approx(direct.distance).margin(1e-6));
    CHECK(close(mapped.size_before, direct.size_before, 1e-5));
    CHECK(close(mapped.size_after, direct.size_after, 1e-5));
    REQUIRE(mapped.regions.size() == direct.regions.size());
    for (size_t i = 0; i < mapped.regions.size(); ++i) {
      CHECK(close(mapped.regions[i].box_min, direct.regions[i].box_min, 1e-5));
      CHECK(close(mapped.regions[i].box_max, direct.regions[i].box_max, 1e-5));
      CHECK(close(mapped.regions[i].centroid, direct.regions[i].centroid, 1e-5));
      CHECK(mapped.regions[i].area_added == Approx(direct.regions[i].area_added));
    }
  }
}

namespace {

// Two versions of two twins of one single-body part, the second turned 90° about z; in the
// second version both got the same dent and move (the second's turned along). Flow 1 is the
// twin at at_a, flow 2 the one at at_b.
const Vec3 at_a(-10, 0, 0), at_b(10, 5, 0);

struct Twins {
  std::vector<Keyframe> frames;
  Timeline timeline;
};

Twins edited_twins(SurfacePool* pool = nullptr) {
  const Mesh body = single_body();
  const Mesh edited = transform(dented(body), Eigen::Matrix3d::Identity(), Vec3(0.5, 0.25, 0));
  Mesh v0 = transform(body, Eigen::Matrix3d::Identity(), at_a);
  append(v0, transform(body, kQuarterZ, at_b));
  Mesh v1 = transform(edited, Eigen::Matrix3d::Identity(), at_a);
  append(v1, transform(edited, kQuarterZ, at_b));
  Twins out;
  out.frames = {make_keyframe(v0, {}, pool), make_keyframe(v1, {}, pool)};
  REQUIRE(out.frames[0].components.size() == 2);
  REQUIRE(out.frames[1].components.size() == 2);
  // Which component is which twin: the one nearer to at_a is the first.
  auto index_near = [](const Keyframe& k, const Vec3& p) {
    return (k.components[0].centroid - p).norm() < (k.components[1].centroid - p).norm() ? 0u : 1u;
  };
  Timeline& t = out.timeline;
  t.flow_of = {{0, 0}, {0, 0}};
  for (uint32_t id : {1u, 2u}) {
    const Vec3& place = id == 1 ? at_a : at_b;
    Flow f;
    f.id = f.group = id;
    f.components = {{0, index_near(out.frames[0], place)}, {1, index_near(out.frames[1], place)}};
    for (auto [j, c] : f.components) t.flow_of[j][c] = id;
    t.flows.push_back(f);
  }
  return out;
}

}  // namespace

TEST_CASE("detect_operations: twins edited alike, one turned a quarter, get the same ops mapped",
          "[analysis]") {
  Twins twins = edited_twins();
  detect_operations(twins.frames, twins.timeline);
  std::vector<const Event*> a, b;
  for (const Event& e : twins.timeline.events) (e.flow == 1 ? a : b).push_back(&e);
  REQUIRE(a.size() == b.size());
  REQUIRE(!a.empty());
  for (size_t i = 0; i < a.size(); ++i) {
    CAPTURE(std::string(op_name(a[i]->op)));
    CHECK(a[i]->op == b[i]->op);
    CHECK(close(kQuarterZ * a[i]->translation, b[i]->translation, 1e-9));
    CHECK(a[i]->rotation_degrees == Approx(b[i]->rotation_degrees).margin(1e-9));
    CHECK(close(kQuarterZ * a[i]->rotation_axis, b[i]->rotation_axis, 1e-9));
    CHECK(close(kQuarterZ.cwiseAbs() * a[i]->size[1], b[i]->size[1], 1e-9));
    REQUIRE(a[i]->regions.size() == b[i]->regions.size());
    for (size_t r = 0; r < a[i]->regions.size(); ++r)
      CHECK(close(kQuarterZ * (a[i]->regions[r].centroid - at_a) + at_b, b[i]->regions[r].centroid,
                  1e-9));
  }
}

TEST_CASE("detect_operations: a copy's comparison is remembered apart from compare_parts' own",
          "[analysis]") {
  // With a memo, the twin that was registered is remembered under its compare_parts key and
  // the copy under a key of its own: a second run finds both (the same events, no new entry),
  // and compare_parts on the copy's pair does not get the copy's mapped comparison.
  SurfacePool pool;
  Twins first = edited_twins(&pool);
  ComparisonMemo memo;
  {
    UseComparisonMemo use(&memo);
    detect_operations(first.frames, first.timeline);
  }
  CHECK(memo.size() == 2);
  Twins second = edited_twins(&pool);
  {
    UseComparisonMemo use(&memo);
    detect_operations(second.frames, second.timeline);
  }
  CHECK(memo.size() == 2);
  REQUIRE(first.timeline.events.size() == second.timeline.events.size());
  for (size_t i = 0; i < first.timeline.events.size(); ++i) {
    const Event &x = first.timeline.events[i], &y = second.timeline.events[i];
    CHECK(x.op == y.op);
    CHECK(x.flow == y.flow);
    CHECK(x.translation == y.translation);
    CHECK(x.size[1] == y.size[1]);
  }
  // Each twin's pair through compare_parts with the memo: one is the remembered registration,
  // the other is computed (a third entry), not the copy's entry.
  CompareOptions options;
  options.tolerance = shape_tolerance(std::max(first.frames[0].scale, first.frames[1].scale), 1e-4);
  UseComparisonMemo use(&memo);
  for (const Flow& f : first.timeline.flows) {
    const auto [p, cp] = f.components[0];
    const auto [j, cj] = f.components[1];
    compare_parts(first.frames[p].surface(cp), first.frames[p].components[cp],
                  first.frames[j].surface(cj), first.frames[j].components[cj], options);
  }
  CHECK(memo.size() == 3);
}
