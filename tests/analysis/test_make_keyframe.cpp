#include <catch2/catch.hpp>

#include "analysis/keyframe_wire.hpp"
#include "analysis/make_keyframe.hpp"
#include "support/mesh_builders.hpp"
#include "support/table_model.hpp"
#include "util/parallel.hpp"

using namespace meshlog;

TEST_CASE("make_keyframe: an empty mesh gives an empty keyframe", "[analysis]") {
  const Keyframe frame = make_keyframe(Mesh{});
  CHECK(frame.components.empty());
  CHECK(frame.polygons == 0);
  CHECK(frame.groups == 0);
  CHECK(frame.scale == 0);
}

TEST_CASE("make_keyframe: only degenerate triangles give an empty keyframe", "[analysis]") {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  mesh.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 1, 7}};  // collinear, repeated, out of range
  const Keyframe frame = make_keyframe(mesh);
  CHECK(frame.components.empty());
  CHECK(frame.polygons == 0);
  CHECK(frame.scale == 0);
}

TEST_CASE("make_keyframe: a table splits into its parts", "[analysis]") {
  // A 2 x 1 x 0.1 top, four legs hanging below it (outside its box: roots) and a thin coaster
  // inside the top's box (its child). Legs are one self-similarity group.
  Mesh table = test::box({0, 0, 1}, {2, 1, 0.1});
  for (double x : {-0.9, 0.9})
    for (double y : {-0.4, 0.4}) test::append(table, test::box({x, y, 0.5}, {0.1, 0.1, 1}));
  test::append(table, test::box({0, 0, 1}, {0.2, 0.2, 0.05}));  // a coaster inside the top
  const Keyframe frame = make_keyframe(test::soup(table));      // as an STL would store it
  REQUIRE(frame.components.size() == 6);
  CHECK(frame.polygons == 72);
  CHECK(frame.groups == 3);
  CHECK(frame.bbox_min.isApprox(Vec3(-1, -0.5, 0)));
  CHECK(frame.bbox_max.isApprox(Vec3(1, 0.5, 1.05)));
  CHECK(frame.scale == Approx(Vec3(2, 1, 1.05).norm()));
  const Component& top = frame.components[0];
  CHECK(top.polygons == 12);
  CHECK(top.extents.isApprox(Vec3(2, 1, 0.1)));
  CHECK(top.area == Approx(2 * (2 * 1 + 2 * 0.1 + 1 * 0.1)));
  CHECK(top.parent == -1);
  for (int leg = 1; leg <= 4; ++leg) {
    CHECK(frame.components[leg].parent == -1);
    CHECK(frame.components[leg].group == 1);
  }
  CHECK(frame.components[5].parent == 0);
  CHECK(frame.components[2].centroid.isApprox(Vec3(-0.9, 0.4, 0.5)));
}

TEST_CASE("make_keyframe: a component takes its majority name", "[analysis]") {
  Mesh mesh;
  test::append(mesh, test::unit_cube(), "cube");
  test::append(mesh, test::box({5, 0, 0}, {1, 1, 1}), "left");
  // The second cube: 12 triangles "left"; relabel 7 of them "right" (majority right), the third
  // cube splits 6/6 between "b" and "a", and the lower name index wins the tie.
  mesh.names.push_back("right");
  for (int f = 12; f < 19; ++f) mesh.triangle_names[f] = 2;
  test::append(mesh, test::box({10, 0, 0}, {1, 1, 1}), "b");
  test::append(mesh, Mesh{}, "a");
  const auto b = static_cast<uint32_t>(mesh.names.size() - 2), a = b + 1;
  REQUIRE(mesh.names[b] == "b");
  REQUIRE(mesh.names[a] == "a");
  for (int f = 24; f < 30; ++f) mesh.triangle_names[f] = a;
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 3);
  CHECK(frame.names == mesh.names);
  CHECK(frame.components[0].name == 0);
  CHECK(frame.components[1].name == 2);
  CHECK(frame.components[2].name == static_cast<int32_t>(b));
}

TEST_CASE("make_keyframe: without names every component is unnamed", "[analysis]") {
  Mesh mesh = test::unit_cube();
  test::append(mesh, test::box({5, 0, 0}, {1, 1, 1}));
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 2);
  for (const Component& c : frame.components) CHECK(c.name == -1);
}

TEST_CASE("make_keyframe: degenerate triangles are not counted", "[analysis]") {
  Mesh mesh = test::unit_cube();
  mesh.triangles.push_back({0, 0, 1});
  mesh.triangles.push_back({0, 1, 1});
  const Keyframe frame = make_keyframe(mesh);
  REQUIRE(frame.components.size() == 1);
  CHECK(frame.polygons == 12);
  CHECK(frame.components[0].polygons == 12);
  CHECK(frame.components[0].area == Approx(6));
}

namespace {

// Everything of a keyframe the analysis reads, as the cache stores it: equal bytes, equal frames.
std::string keyframe_bytes(const Keyframe& frame) {
  return encode_keyframe("key", {frame, "", ""});
}

}  // namespace

TEST_CASE("make_keyframe: shared vertices give the keyframe their soup gives", "[analysis]") {
  // An indexed mesh with no position twice is its own weld (no copy is made); the same triangles
  // as an STL soup go through the weld. Both must be the same keyframe, bit for bit, names,
  // surfaces and hashes included, and also at a scale that is analysed in a unit of its own.
  for (double scale : {1.0, 0x1p-600}) {
    const Mesh indexed =
        test::transform(test::table_model({.lamp = true}), scale * Eigen::Matrix3d::Identity());
    const Keyframe shared = make_keyframe(indexed);
    const Keyframe welded = make_keyframe(test::soup(indexed));
    REQUIRE(shared.components.size() == 6);
    CHECK(shared.unit_exponent == welded.unit_exponent);
    CHECK(keyframe_bytes(shared) == keyframe_bytes(welded));
  }
}

TEST_CASE("make_keyframe: a position listed twice is still one vertex", "[analysis]") {
  // OBJ may list the same point under two indices. Box b's corner (0.5, 0.5, 0.5) is box a's
  // corner too, but b names its own copy: welding joins them into one part, and a triangle of a
  // that uses the copy instead of its own index changes nothing.
  Mesh a = test::box({0, 0, 0}, {1, 1, 1});
  const Mesh b = test::box({1, 1, 1}, {1, 1, 1});
  const Keyframe alone = make_keyframe(a);
  Mesh twice = a;
  twice.positions.push_back(a.positions[a.triangles[0][0]]);
  twice.triangles[0][0] = static_cast<uint32_t>(twice.positions.size() - 1);
  CHECK(keyframe_bytes(make_keyframe(twice)) == keyframe_bytes(alone));

  Mesh touching = a;
  test::append(touching, b);
  REQUIRE(touching.positions.size() == 16);  // the shared corner is there twice
  const Keyframe joined = make_keyframe(touching);
  REQUIRE(joined.components.size() == 1);
  CHECK(joined.components[0].polygons == 24);
  CHECK(joined.surface(0).positions.size() == 15);
}

TEST_CASE("make_keyframe: a big model is the same keyframe on one thread and on several",
          "[analysis]") {
  // Past 100,000 triangles the parts are described on several threads: 24 named spheres of
  // 5,120 triangles and 24 boxes (122,880 + 288 triangles), some parts the same bytes as others,
  // must give the very keyframe one thread gives, through a pool and without one.
  Mesh mesh;
  for (int i = 0; i < 24; ++i) {
    test::append(mesh, test::icosphere({3.0 * (i % 6), 3.0 * (i / 6), 0}, 1 + 0.1 * (i % 3), 4),
                 "sphere " + std::to_string(i % 5));
    test::append(mesh, test::box({3.0 * (i % 6), 3.0 * (i / 6), 2}, {1, 0.5, 0.25}), "box");
  }
  REQUIRE(mesh.triangles.size() > 100000);
  set_max_threads(1);
  const std::string one = keyframe_bytes(make_keyframe(mesh));
  for (size_t threads : {2, 3, 8}) {
    set_max_threads(threads);
    SurfacePool pool;
    CHECK(keyframe_bytes(make_keyframe(mesh)) == one);
    CHECK(keyframe_bytes(make_keyframe(mesh, {}, &pool)) == one);
  }
  set_max_threads(0);
}

TEST_CASE("make_keyframe: a big indexed model that repeats a vertex welds it on every thread count",
          "[analysis]") {
  // An indexed file past 100,000 triangles has its components found beside the weld, over its
  // own vertices; they are the answer only when nothing is welded. Here one triangle of the
  // first sphere names a second copy of a corner, so the weld joins them and the sphere stays
  // one part, as on one thread.
  Mesh mesh;
  for (int i = 0; i < 24; ++i)
    test::append(mesh, test::icosphere({3.0 * (i % 6), 3.0 * (i / 6), 0}, 1, 4));
  REQUIRE(mesh.triangles.size() > 100000);
  const uint32_t corner = mesh.triangles[0][0];
  mesh.positions.push_back(mesh.positions[corner]);
  mesh.triangles[0][0] = static_cast<uint32_t>(mesh.positions.size() - 1);
  set_max_threads(1);
  const Keyframe serial = make_keyframe(mesh);
  const std::string one = keyframe_bytes(serial);
  CHECK(serial.components.size() == 24);
  CHECK(serial.surface(0).positions.size() == 2562);  // the copy welded away: 10 * 4^4 + 2
  for (size_t threads : {2, 3}) {
    set_max_threads(threads);
    CHECK(keyframe_bytes(make_keyframe(mesh)) == one);
  }
  set_max_threads(0);
}

TEST_CASE("make_keyframe: through a pool, a version's unchanged parts are the earlier version's",
          "[analysis]") {
  // Two versions of six boxes, the second with box 2 moved: built through one pool, the second
  // shares the five unchanged surfaces (the very objects) and holds its own moved one, and both
  // are the keyframes made without a pool. On one thread; with 24 spheres of 5,120 triangles on
  // several, each part in a block of its own; with 24 of 20,480, a thread's parts in one block
  // (past 4 MB: make_keyframe's PartRoom).
  for (int level : {0, 4, 5}) {
    const int spheres = level > 0 ? 24 : 0;
    auto model = [&](double shift) {
      Mesh mesh;
      for (int i = 0; i < 6; ++i)
        test::append(mesh, test::box({3.0 * i + (i == 2 ? shift : 0), 0, 0}, {1, 0.5, 0.25}));
      for (int i = 0; i < spheres; ++i)
        test::append(mesh, test::icosphere({3.0 * (i % 6), 5 + 3.0 * (i / 6), 0}, 1, level));
      return mesh;
    };
    const Mesh before = model(0), after = model(0.5);
    SurfacePool pool;
    const Keyframe first = make_keyframe(before, {}, &pool);
    const Keyframe second = make_keyframe(after, {}, &pool);
    CHECK(keyframe_bytes(first) == keyframe_bytes(make_keyframe(before)));
    CHECK(keyframe_bytes(second) == keyframe_bytes(make_keyframe(after)));
    REQUIRE(first.components.size() == second.components.size());
    for (size_t c = 0; c < first.components.size(); ++c) {
      INFO("part " << c << ", sphere level " << level);
      if (c == 2) {
        CHECK(second.surfaces[c] != first.surfaces[c]);
        CHECK(second.surface(c).positions[0].x() == first.surface(c).positions[0].x() + 0.5);
      } else {
        CHECK(second.surfaces[c] == first.surfaces[c]);
      }
    }
  }
}
