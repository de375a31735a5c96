// Mesh builders for tests: small meshes whose parts, sizes and areas are known by construction.
// Every builder returns a welded mesh (shared vertices, consistent outward winding) with no
// names; use `append` to combine parts and name them, `soup` to turn a mesh into an STL-like
// triangle soup, `transform` to move it.
//
// Example: a table of a top and four legs, the legs named "leg":
//   Mesh table = box({0, 0, 1}, {2, 1, 0.1});
//   for (double x : {-0.9, 0.9})
//     for (double y : {-0.4, 0.4}) append(table, box({x, y, 0.5}, {0.1, 0.1, 1}), "leg");
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

#include "io/mesh.hpp"

namespace meshlog::test {

// A closed box: 8 vertices, 12 triangles. `size` holds the full side lengths along the box's own
// x, y, z before `rotation` (any rotation matrix) is applied about the centre. Sides may be 0
// (a flat box then has coincident faces, its area counts both sides: use `grid` for a plate).
Mesh box(const Vec3& center, const Vec3& size,
         const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());

// The axis-aligned cube [0,1]^3: 8 vertices, 12 triangles, area 6, volume 1.
Mesh unit_cube();

// A flat rectangle in the z = 0 plane, centred at the origin, `width` along x and `height` along
// y, split into nx by ny cells of two triangles each: (nx+1)(ny+1) vertices, 2*nx*ny triangles,
// normal +z. Preconditions: nx, ny >= 1.
Mesh grid(double width, double height, uint32_t nx = 1, uint32_t ny = 1);

// A sphere approximated by an icosahedron subdivided `subdivisions` times (0..6), every vertex at
// exactly `radius` from `center` up to rounding: 20 * 4^subdivisions triangles.
Mesh icosphere(const Vec3& center, double radius, uint32_t subdivisions = 2);

// A closed cylinder along z, centred at `center`, with `segments` (>= 3) sides and capped ends:
// 2*segments + 2 vertices, 4*segments triangles.
Mesh cylinder(const Vec3& center, double radius, double height, uint32_t segments = 32);

// Appends `part` to `mesh` (indices shifted). Naming: with a non-empty `name`, every triangle of
// `part` gets that name (reusing an equal entry of mesh.names); with an empty `name`, the part's
// own names are carried over. Once any triangle is named, every triangle is: triangles that would
// have none get the name "" so that triangle_names stays #F long.
void append(Mesh& mesh, const Mesh& part, const std::string& name = "");

// `mesh` with every position p replaced by rotation * p + translation.
Mesh transform(Mesh mesh, const Eigen::Matrix3d& rotation, const Vec3& translation = Vec3::Zero());

// `mesh` as a triangle soup, the way STL stores it: three fresh vertices per triangle, positions
// copied exactly (so welding exact bit patterns recovers the original vertices).
Mesh soup(const Mesh& mesh);

// A rotation drawn deterministically from `seed` (uniform over rotations; same seed, same matrix
// on every platform, since it uses its own generator rather than <random> distributions).
Eigen::Matrix3d random_rotation(uint64_t seed);

// Total surface area of the non-degenerate triangles of `mesh`.
double surface_area(const Mesh& mesh);

}  // namespace meshlog::test
