// Issue 11, item 5: a model at 1e-160 (or 1e308) read as "parts 0, polygons 0", so in a history
// every part was "deleted". The table model scaled by powers of two (where the analysis must give
// the same bits as at scale 1) and by powers of ten (rounded coordinates: the same parts and ops).
#include <catch2/catch.hpp>
#include <cmath>

#include "analysis/analyze.hpp"
#include "analysis/make_keyframe.hpp"
#include "analysis/unit_exponent.hpp"
#include "render/render_summary.hpp"
#include "support/mesh_builders.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

namespace {

Mesh scaled(Mesh mesh, double factor) {
  for (Vec3& p : mesh.positions) p *= factor;
  return mesh;
}

// log2 of a stored value in the file's units, which may be past the range of a double.
double log2_in_file_units(double stored, int exponent) {
  return std::log2(stored) + exponent;
}

const test::TableEdits kEdited = {.drop_leg = true, .lamp = true, .top_lift = 0.2};

}  // namespace

TEST_CASE("unit_exponent: ordinary sizes keep the file's units", "[analysis]") {
  const Mesh table = test::table_model();
  CHECK(unit_exponent(table.positions) == 0);
  CHECK(unit_exponent(scaled(table, 1e15).positions) == 0);
  CHECK(unit_exponent(scaled(table, 1e-15).positions) == 0);
  CHECK(unit_exponent(scaled(table, 0x1p-530).positions) == -529);  // the 2-unit top: [1, 2)
  CHECK(unit_exponent(scaled(table, 0x1p1000).positions) == 1001);
  // A small part far from the origin: its coordinates, not its size, set the unit.
  CHECK(unit_exponent(scaled(test::unit_cube(), 1).positions) == 0);
  Mesh far = test::box(Vec3(1e200, 0, 0), Vec3(1e190, 1e190, 1e190));
  CHECK(std::ilogb(1e200) - unit_exponent(far.positions) <= 480);
}

TEST_CASE("make_keyframe: a model keeps its parts at any scale", "[analysis]") {
  const Keyframe reference = make_keyframe(test::soup(test::table_model()));
  REQUIRE(reference.components.size() == 5);
  for (int power : {-530, -1000, 1000, 1020}) {
    INFO("scale 2^" << power);
    const Keyframe k = make_keyframe(test::soup(scaled(test::table_model(), std::ldexp(1, power))));
    REQUIRE(k.components.size() == reference.components.size());
    CHECK(k.polygons == reference.polygons);
    CHECK(k.groups == reference.groups);
    // Stored in the unit 2^e, the scaled model is the reference times 2^(power - e): exactly.
    const int shift = k.unit_exponent - power;
    for (size_t c = 0; c < k.components.size(); ++c) {
      const Component &a = k.components[c], &b = reference.components[c];
      CHECK(a.polygons == b.polygons);
      CHECK(a.parent == b.parent);
      CHECK(a.group == b.group);
      CHECK(a.name == b.name);
      CHECK(std::ldexp(a.area, 2 * shift) == b.area);
      CHECK(std::ldexp(a.volume, 3 * shift) == b.volume);
      for (int d = 0; d < 3; ++d) {
        CHECK(std::ldexp(a.extents[d], shift) == b.extents[d]);
        CHECK(std::ldexp(a.centroid[d], shift) == b.centroid[d]);
      }
    }
  }
  for (double factor : {1e-160, 1e-300, 1e300, 1e308}) {
    INFO("scale " << factor);
    const Keyframe k = make_keyframe(test::soup(scaled(test::table_model(), factor)));
    REQUIRE(k.components.size() == reference.components.size());
    CHECK(k.polygons == reference.polygons);
    CHECK(k.groups == reference.groups);
    for (size_t c = 0; c < k.components.size(); ++c) {
      const Component &a = k.components[c], &b = reference.components[c];
      CHECK(a.parent == b.parent);
      CHECK(log2_in_file_units(a.area, 2 * k.unit_exponent) ==
            Approx(std::log2(b.area) + 2 * std::log2(factor)));
      CHECK(log2_in_file_units(a.extents[0], k.unit_exponent) ==
            Approx(std::log2(b.extents[0]) + std::log2(factor)));
    }
  }
}

TEST_CASE("analyze: a two-version history reports the same operations at any scale", "[analysis]") {
  const auto ops = [](double factor) {
    std::vector<Keyframe> frames = {make_keyframe(scaled(test::table_model(), factor)),
                                    make_keyframe(scaled(test::table_model(kEdited), factor))};
    express_in_common_unit(frames);
    return std::pair(analyze(frames), frames[1].unit_exponent);
  };
  const auto kinds = [](const Timeline& t) {
    std::vector<std::pair<Op, uint32_t>> out;
    for (const Event& e : t.events) out.emplace_back(e.op, e.flow);
    return out;
  };
  const auto reference = kinds(ops(1).first);
  REQUIRE(reference.size() >= 3);  // leg deleted, lamp added, top moved
  for (double factor : {0x1p-530, 0x1p1000, 1e-160, 1e300, 1e308}) {
    INFO("scale " << factor);
    const auto [t, exponent] = ops(factor);
    CHECK(kinds(t) == reference);
    int moves = 0;
    for (const Event& e : t.events)
      if (e.op == Op::translated) {  // the top lifted by 0.2 · factor
        ++moves;
        CHECK(e.translation.x() == 0);
        CHECK(log2_in_file_units(e.translation.z(), exponent) == Approx(std::log2(0.2 * factor)));
      }
    CHECK(moves == 1);
  }
}

TEST_CASE("express_in_common_unit: versions in different units compare in one", "[analysis]") {
  // The first version under 2^64 across keeps the file's units, the second is 4x larger and
  // past it: analysed apart they would be in different units, compared they must not differ.
  std::vector<Keyframe> frames = {make_keyframe(scaled(test::table_model(), 0x1p62)),
                                  make_keyframe(scaled(test::table_model(), 0x1p64))};
  REQUIRE(frames[0].unit_exponent == 0);
  REQUIRE(frames[1].unit_exponent != 0);
  express_in_common_unit(frames);
  CHECK(frames[0].unit_exponent == frames[1].unit_exponent);
  for (size_t c = 0; c < frames[0].components.size(); ++c) {
    CHECK(4 * frames[0].components[c].extents == frames[1].components[c].extents);
    CHECK(16 * frames[0].components[c].area == frames[1].components[c].area);
    // The surfaces too: the pair comparison measures them against the descriptors.
    const PartSurface a = frames[0].surface(uint32_t(c)), b = frames[1].surface(uint32_t(c));
    REQUIRE(!a.empty());
    REQUIRE(a.positions.size() == b.positions.size());
    for (size_t i = 0; i < a.positions.size(); ++i) CHECK(4 * a.positions[i] == b.positions[i]);
  }
}

TEST_CASE("render_summary: numbers of a tiny and a huge model in the file's units", "[render]") {
  const std::string tiny =
      render_summary(make_keyframe(scaled(test::table_model(), 1e-160)), "obj");
  INFO(tiny);
  CHECK(tiny.find("parts 5\n") != std::string::npos);
  CHECK(tiny.find("bounding box (-1e-160, -5e-161, 0) to (1e-160, 5e-161, 1.05e-160)") !=
        std::string::npos);
  const std::string huge = render_summary(make_keyframe(scaled(test::table_model(), 1e300)), "obj");
  INFO(huge);
  CHECK(huge.find("parts 5\n") != std::string::npos);
  CHECK(huge.find("centroid (0, 0, 1e+300), box 2e+300 × 1e+300 × 1e+299") != std::string::npos);
}
