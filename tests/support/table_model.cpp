#include "support/table_model.hpp"

#include "support/git_repo.hpp"

#include "support/mesh_builders.hpp"
#include "write_mesh.hpp"

namespace meshlog::test {

// Splits every triangle into four at its edge midpoints. Midpoints are computed as (a + b) / 2,
// which is the same double from either side of an edge, so the analysis welds them back into one
// connected part: same box, same area, 4x the polygons.
static Mesh subdivide(const Mesh& in) {
  Mesh out;
  for (const auto& t : in.triangles) {
    const Vec3 &a = in.positions[t[0]], &b = in.positions[t[1]], &c = in.positions[t[2]];
    Vec3 ab = (a + b) / 2, bc = (b + c) / 2, ca = (c + a) / 2;
    for (const auto& tri : {std::array<Vec3, 3>{a, ab, ca}, {ab, b, bc}, {ca, bc, c},
                            {ab, bc, ca}}) {
      uint32_t base = uint32_t(out.positions.size());
      for (const Vec3& p : tri) out.positions.push_back(p);
      out.triangles.push_back({base, base + 1, base + 2});
    }
  }
  return out;
}

Mesh table_model(const TableEdits& edits) {
  Mesh m;
  Vec3 top_center(0, 0, 1 + edits.top_lift), top_size(2, 1, 0.1);
  Mesh top = box(top_center, top_size);
  if (edits.refine_top) top = subdivide(top);
  append(m, top, "top");
  for (double x : {-0.9, 0.9})
    for (double y : {-0.4, 0.4}) {
      if (edits.drop_leg && x > 0 && y > 0) continue;
      append(m, box(Vec3(x, y, 0.5), Vec3(0.1, 0.12, 1)), "leg");
    }
  if (edits.lamp) append(m, icosphere(Vec3(0, 0, 1.6), 0.2, 2), "lamp");
  return m;
}

void table_history(GitRepo& repo, const std::string& lamp_subject) {
  repo.write("model.obj", table_obj());
  repo.commit("A table");
  repo.write("model.obj", table_obj({.drop_leg = true}));
  repo.commit("Remove a leg");
  repo.write("model.obj", table_obj({.drop_leg = true, .lamp = true}));
  repo.commit(lamp_subject);
}

std::string table_obj(const TableEdits& edits) { return write_mesh(table_model(edits), "obj"); }

}  // namespace meshlog::test
