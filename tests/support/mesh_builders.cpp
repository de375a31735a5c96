#include "support/mesh_builders.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

namespace meshlog::test {

Mesh box(const Vec3& center, const Vec3& size, const Eigen::Matrix3d& rotation) {
  Mesh mesh;
  const Vec3 half = size / 2;
  // Corner i has bit 0 = +x, bit 1 = +y, bit 2 = +z.
  for (uint32_t i = 0; i < 8; ++i) {
    const Vec3 local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                     (i & 4) ? half.z() : -half.z());
    mesh.positions.push_back(center + rotation * local);
  }
  // Two triangles per face, wound counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1},   // -z
                    {4, 5, 7}, {4, 7, 6},   // +z
                    {0, 1, 5}, {0, 5, 4},   // -y
                    {2, 6, 7}, {2, 7, 3},   // +y
                    {0, 4, 6}, {0, 6, 2},   // -x
                    {1, 3, 7}, {1, 7, 5}};  // +x
  return mesh;
}

Mesh unit_cube() {
  return box(Vec3(0.5, 0.5, 0.5), Vec3(1, 1, 1));
}

Mesh grid(double width, double height, uint32_t nx, uint32_t ny) {
  assert(nx >= 1 && ny >= 1);
  Mesh mesh;
  for (uint32_t j = 0; j <= ny; ++j)
    for (uint32_t i = 0; i <= nx; ++i)
      mesh.positions.emplace_back(-width / 2 + width * i / nx, -height / 2 + height * j / ny, 0);
  const auto at = [nx](uint32_t i, uint32_t j) { return j * (nx + 1) + i; };
  for (uint32_t j = 0; j < ny; ++j)
    for (uint32_t i = 0; i < nx; ++i) {
      mesh.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      mesh.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return mesh;
}

Mesh icosphere(const Vec3& center, double radius, uint32_t subdivisions) {
  assert(subdivisions <= 6);
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> unit = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                            {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                            {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (Vec3& p : unit) p.normalize();
  std::vector<std::array<uint32_t, 3>> faces = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (uint32_t s = 0; s < subdivisions; ++s) {
    // Midpoints are shared between the two faces of an edge, so the sphere stays welded.
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> midpoint;
    const auto mid = [&](uint32_t a, uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoint.find(key);
      if (found != midpoint.end()) return found->second;
      unit.push_back((unit[a] + unit[b]).normalized());
      const auto index = static_cast<uint32_t>(unit.size() - 1);
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<std::array<uint32_t, 3>> finer;
    for (const auto& f : faces) {
      const uint32_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    faces = std::move(finer);
  }
  Mesh mesh;
  for (const Vec3& p : unit) mesh.positions.push_back(center + radius * p);
  mesh.triangles = std::move(faces);
  return mesh;
}

Mesh cylinder(const Vec3& center, double radius, double height, uint32_t segments) {
  assert(segments >= 3);
  Mesh mesh;
  for (uint32_t k = 0; k < 2; ++k)
    for (uint32_t i = 0; i < segments; ++i) {
      const double a = 2 * std::numbers::pi * i / segments;
      mesh.positions.push_back(
          center + Vec3(radius * std::cos(a), radius * std::sin(a), k ? height / 2 : -height / 2));
    }
  const uint32_t bottom = 2 * segments, top = 2 * segments + 1;
  mesh.positions.push_back(center - Vec3(0, 0, height / 2));
  mesh.positions.push_back(center + Vec3(0, 0, height / 2));
  for (uint32_t i = 0; i < segments; ++i) {
    const uint32_t j = (i + 1) % segments;
    mesh.triangles.push_back({i, j, segments + j});
    mesh.triangles.push_back({i, segments + j, segments + i});
    mesh.triangles.push_back({bottom, j, i});
    mesh.triangles.push_back({top, segments + i, segments + j});
  }
  return mesh;
}

namespace {

uint32_t name_index(Mesh& mesh, const std::string& name) {
  const auto found = std::find(mesh.names.begin(), mesh.names.end(), name);
  if (found != mesh.names.end()) return static_cast<uint32_t>(found - mesh.names.begin());
  mesh.names.push_back(name);
  return static_cast<uint32_t>(mesh.names.size() - 1);
}

}  // namespace

void append(Mesh& mesh, const Mesh& part, const std::string& name) {
  const auto offset = static_cast<uint32_t>(mesh.positions.size());
  const size_t before = mesh.triangles.size();
  mesh.positions.insert(mesh.positions.end(), part.positions.begin(), part.positions.end());
  for (const auto& t : part.triangles)
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});

  const bool part_named = !name.empty() || !part.triangle_names.empty();
  const bool mesh_named = !mesh.triangle_names.empty() || (before == 0 && !mesh.names.empty());
  if (!part_named && !mesh_named) return;
  if (mesh.triangle_names.size() < before) mesh.triangle_names.resize(before, name_index(mesh, ""));
  if (!name.empty()) {
    mesh.triangle_names.resize(mesh.triangles.size(), name_index(mesh, name));
  } else if (!part.triangle_names.empty()) {
    for (uint32_t n : part.triangle_names)
      mesh.triangle_names.push_back(name_index(mesh, part.names[n]));
  } else {
    mesh.triangle_names.resize(mesh.triangles.size(), name_index(mesh, ""));
  }
}

Mesh transform(Mesh mesh, const Eigen::Matrix3d& rotation, const Vec3& translation) {
  for (Vec3& p : mesh.positions) p = rotation * p + translation;
  return mesh;
}

Mesh soup(const Mesh& mesh) {
  Mesh out;
  out.names = mesh.names;
  out.triangle_names = mesh.triangle_names;
  out.format = "stl";
  for (const auto& t : mesh.triangles) {
    const auto base = static_cast<uint32_t>(out.positions.size());
    for (uint32_t k = 0; k < 3; ++k) out.positions.push_back(mesh.positions[t[k]]);
    out.triangles.push_back({base, base + 1, base + 2});
  }
  return out;
}

Eigen::Matrix3d random_rotation(uint64_t seed) {
  // splitmix64: a fixed, portable sequence; a random unit quaternion from four of its numbers.
  const auto next = [&seed]() {
    uint64_t z = (seed += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;  // [0, 1)
  };
  const double u1 = next(), u2 = 2 * std::numbers::pi * next(), u3 = 2 * std::numbers::pi * next();
  const Eigen::Quaterniond q(std::sqrt(u1) * std::cos(u3), std::sqrt(1 - u1) * std::sin(u2),
                             std::sqrt(1 - u1) * std::cos(u2), std::sqrt(u1) * std::sin(u3));
  return q.normalized().toRotationMatrix();
}

double surface_area(const Mesh& mesh) {
  double area = 0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.positions[t[1]] - mesh.positions[t[0]])
                      .cross(mesh.positions[t[2]] - mesh.positions[t[0]])
                      .norm();
  return area;
}

}  // namespace meshlog::test
