// bench-guard: what running Assimp in a guarded child costs per file, and proof that the native
// formats do not pay it.
//
//   bench-guard      generates height fields of 2, 20,000 and 500,000 triangles in memory
//
// Prints, best of 5 wall-clock runs each (9 for the native readers), the two sides alternated:
//   - Assimp (COLLADA, and OBJ through Assimp for a big mesh): read_assimp in this process
//     against read_assimp_guarded (fork, limits, the mesh back over the socket), the difference
//     being the guard's cost; once more for the smallest file with 1 GiB of this process's
//     memory touched, since fork(2) copies the page tables;
//   - native OBJ, STL, PLY and OFF: their reader called directly against load_mesh, which
//     dispatches them before the guard is ever reached.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "io/load_mesh.hpp"
#include "io/read_assimp.hpp"
#include "io/read_assimp_guarded.hpp"
#include "io/read_obj.hpp"
#include "io/read_off.hpp"
#include "io/read_ply.hpp"
#include "io/read_stl.hpp"
#include "write_mesh.hpp"

namespace {

using meshlog::LoadResult;
using meshlog::Mesh;

// A height field of n x n vertices: 2 (n-1)^2 triangles, one named part.
Mesh grid(int n) {
  Mesh m;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.positions.emplace_back(i * 0.013, j * 0.017, 0.3 * std::sin(i * 0.05) * std::cos(j * 0.07));
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      uint32_t a = uint32_t(j * n + i), b = a + 1, c = a + uint32_t(n), d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  m.names = {"field"};
  m.triangle_names.assign(m.triangles.size(), 0);
  return m;
}

std::string collada(const Mesh& m) {
  std::string floats, indices;
  for (const auto& p : m.positions)
    floats += fmt::format("{:.6f} {:.6f} {:.6f} ", p.x(), p.y(), p.z());
  for (const auto& t : m.triangles) indices += fmt::format("{} {} {} ", t[0], t[1], t[2]);
  return fmt::format(R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
<library_geometries><geometry id="g"><mesh>
<source id="p"><float_array id="pa" count="{}">{}</float_array>
<technique_common><accessor source="#pa" count="{}" stride="3">
<param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
</accessor></technique_common></source>
<vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
<triangles count="{}"><input semantic="VERTEX" source="#v" offset="0"/><p>{}</p></triangles>
</mesh></geometry></library_geometries>
<library_visual_scenes><visual_scene id="s"><node id="field" name="field">
<instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
<scene><instance_visual_scene url="#s"/></scene></COLLADA>
)",
                     3 * m.positions.size(), floats, m.positions.size(), m.triangles.size(),
                     indices);
}

std::string off(const Mesh& m) {
  std::string out = fmt::format("OFF\n{} {} 0\n", m.positions.size(), m.triangles.size());
  for (const auto& p : m.positions)
    out += fmt::format("{:.6f} {:.6f} {:.6f}\n", p.x(), p.y(), p.z());
  for (const auto& t : m.triangles) out += fmt::format("3 {} {} {}\n", t[0], t[1], t[2]);
  return out;
}

// Best wall-clock milliseconds of `runs` calls; aborts the bench when a load fails.
double best_ms(const std::function<LoadResult()>& load, int runs = 5) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    auto start = std::chrono::steady_clock::now();
    LoadResult result = load();
    auto stop = std::chrono::steady_clock::now();
    if (!result.ok()) {
      fmt::print(stderr, "bench-guard: load failed: {}\n", result.error);
      std::exit(1);
    }
    best = std::min(best, std::chrono::duration<double, std::milli>(stop - start).count());
  }
  return best;
}

void assimp_row(const std::string& what, const std::string& bytes, const std::string& ext,
                size_t triangles) {
  meshlog::ReadLimits limits;
  double direct = 1e300, guarded = 1e300;
  for (int r = 0; r < 5; ++r) {
    direct = std::min(direct, best_ms([&] { return meshlog::read_assimp(bytes, ext); }, 1));
    guarded = std::min(
        guarded, best_ms([&] { return meshlog::read_assimp_guarded(bytes, ext, {}, limits); }, 1));
  }
  fmt::print("{:<28} {:>9} {:>10.2f} {:>10.2f} {:>10.2f} {:>+8.1f}%\n", what, triangles, direct,
             guarded, guarded - direct, 100 * (guarded - direct) / direct);
}

using Reader = LoadResult (*)(std::string_view);

void native_row(const std::string& what, const std::string& bytes, const std::string& name,
                Reader reader, size_t triangles) {
  // Alternated, so that the load of a shared machine falls on both alike.
  double direct = 1e300, through = 1e300;
  for (int r = 0; r < 9; ++r) {
    direct = std::min(direct, best_ms([&] { return reader(bytes); }, 1));
    through = std::min(through, best_ms([&] { return meshlog::load_mesh(bytes, name); }, 1));
  }
  fmt::print("{:<28} {:>9} {:>10.3f} {:>10.3f} {:>10.3f} {:>+8.1f}%\n", what, triangles, direct,
             through, through - direct, 100 * (through - direct) / direct);
}

}  // namespace

int main() {
  Mesh tiny = grid(2), mid = grid(101), big = grid(501);
  std::string head = fmt::format("{:<28} {:>9} {:>10} {:>10} {:>10} {:>9}\n", "file", "triangles",
                                 "direct ms", "via ms", "cost ms", "cost");
  fmt::print("Assimp in this process (direct) against read_assimp_guarded (via); best of 5\n{}",
             head);
  assimp_row("collada", collada(tiny), "dae", tiny.triangles.size());
  assimp_row("collada", collada(mid), "dae", mid.triangles.size());
  assimp_row("collada", collada(big), "dae", big.triangles.size());
  assimp_row("obj through assimp", meshlog::write_mesh(big, "obj"), "obj", big.triangles.size());
  {
    // fork(2) copies the page tables of everything this process has touched.
    std::vector<char> ballast(size_t{1} << 30);
    for (size_t i = 0; i < ballast.size(); i += 4096) ballast[i] = char(i);
    assimp_row("collada, 1 GiB resident", collada(tiny), "dae", tiny.triangles.size());
    std::memset(ballast.data(), 0, 1);
  }

  fmt::print("\nnative readers called directly (direct) against load_mesh (via); best of 9\n{}",
             head);
  for (const Mesh* m : {&tiny, &big}) {
    native_row("obj", meshlog::write_mesh(*m, "obj"), "m.obj", meshlog::read_obj,
               m->triangles.size());
    native_row("stl", meshlog::write_mesh(*m, "stl"), "m.stl", meshlog::read_stl,
               m->triangles.size());
    native_row("ply", meshlog::write_mesh(*m, "ply"), "m.ply", meshlog::read_ply,
               m->triangles.size());
    native_row("off", off(*m), "m.off", meshlog::read_off, m->triangles.size());
  }
  fmt::print(
      "cost = via - direct. direct reuses this process's warm heap; the child starts\n"
      "with none, so a big import pays a page fault per 4 KiB it allocates. Native\n"
      "formats never fork (load_mesh picks their reader before the guard).\n");
  return 0;
}
