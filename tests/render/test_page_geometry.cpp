// page_geometry and cluster_vertices: what the HTML page stores — each distinct surface once,
// quantized in its own box, and a coarser copy past the triangle budget.
#include <catch2/catch.hpp>
#include <set>

#include "io/read_obj.hpp"
#include "render/cluster_vertices.hpp"
#include "render/page_geometry.hpp"
#include "support/mesh_builders.hpp"
#include "support/report_of.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

TEST_CASE("page_geometry: a part unchanged over versions is stored once", "[render]") {
  // Three versions: the table, the top lifted (a new top surface), a lamp added.
  Report report = test::report_of({{"a.obj", test::table_obj()},
                                   {"b.obj", test::table_obj({.top_lift = 0.5})},
                                   {"c.obj", test::table_obj({.lamp = true, .top_lift = 0.5})}});
  REQUIRE(report.keyframes.size() == 3);
  PageGeometry g = page_geometry(report, 1'000'000);
  std::set<uint64_t> hashes;
  for (const Keyframe& k : report.keyframes)
    for (const Component& c : k.components) hashes.insert(c.hash);
  // Four legs, two tops and a lamp: 7 distinct surfaces over 5 + 5 + 6 parts.
  CHECK(hashes.size() == 7);
  CHECK(g.surfaces.size() == 7);
  CHECK_FALSE(g.decimated);
  CHECK(g.triangles == g.source_triangles);
  for (size_t k = 0; k < report.keyframes.size(); ++k) {
    REQUIRE(g.parts[k].size() == report.keyframes[k].components.size());
    for (size_t j = 0; j < report.keyframes.size(); ++j)
      for (size_t a = 0; a < g.parts[k].size(); ++a)
        for (size_t b = 0; b < g.parts[j].size(); ++b)
          CHECK((g.parts[k][a] == g.parts[j][b]) ==
                (report.keyframes[k].components[a].hash == report.keyframes[j].components[b].hash));
  }
  // The quantized points are within a 65535th of the box of the real ones.
  const Keyframe& k0 = report.keyframes[0];
  PartSurface s = k0.surface(0);
  const PageSurface& q = g.surfaces[g.parts[0][0]];
  REQUIRE(q.positions.size() == s.positions.size() * 3);
  for (size_t i = 0; i < s.positions.size(); ++i)
    for (int a = 0; a < 3; ++a)
      CHECK(std::abs(q.min[a] + q.positions[i * 3 + a] / 65535.0 * q.size[a] - s.positions[i][a]) <=
            q.size[a] / 65535.0 + 1e-12);
}

TEST_CASE("page_geometry: past the budget every surface gets a coarser copy", "[render]") {
  Mesh m = test::icosphere(Vec3::Zero(), 1, 4);  // 5,120 triangles
  test::append(m, test::box(Vec3(3, 0, 0), Vec3(1, 1, 1)));
  std::string obj;
  for (const Vec3& p : m.positions)
    obj += "v " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
           std::to_string(p.z()) + "\n";
  for (const auto& t : m.triangles)
    obj += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
           std::to_string(t[2] + 1) + "\n";
  Report report = test::report_of({{"a.obj", obj}});
  PageGeometry g = page_geometry(report, 1000);
  CHECK(g.decimated);
  CHECK(g.source_triangles == 5120 + 12);
  CHECK(g.triangles > 100);
  CHECK(g.triangles <= 1000 + 12);
  for (const PageSurface& s : g.surfaces)
    CHECK(s.triangles.size() / 3 >= 12);  // the box stays a box
}

TEST_CASE("cluster_vertices: a fine grid keeps the surface, a coarse one merges it away",
          "[render]") {
  Mesh grid = test::grid(1, 1, 8, 8);  // 128 triangles on 81 points
  ClusteredSurface fine = cluster_vertices(grid.positions, grid.triangles, 64);
  CHECK(fine.positions.size() == 81);
  CHECK(fine.triangles.size() == 128);
  ClusteredSurface half = cluster_vertices(grid.positions, grid.triangles, 4);
  CHECK(half.triangles.size() < 128);
  CHECK(half.triangles.size() > 0);
  CHECK(cluster_vertices(grid.positions, grid.triangles, 1).triangles.size() <= 2);
  for (const auto& t : half.triangles)
    for (uint32_t i : t) CHECK(i < half.positions.size());
}
