// Face adjacency comes from OpenMesh's half-edge mesh (the design's choice for connectivity), so
// the regions follow the surface: two bumps that touch only at a corner are two regions, a bump
// that wraps an edge of the part is one.
#include "analysis/changed_regions.hpp"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <mutex>

#include "util/union_find.hpp"

namespace meshlog {

namespace {

using HalfEdgeMesh = OpenMesh::TriMesh_ArrayKernelT<>;

// OpenMesh reports every face it rejects on its error stream, omerr(): one stream for the
// process, which is not safe to use from several threads at once (its accessor connects
// std::cerr on a call without a lock, disable() writes a flag its writers read, and every report
// writes the shared std::ostream), while changed_regions runs on every core (detect_operations).
// So the stream is silenced exactly once, by the first caller, and faces are added to a mesh
// under this lock. A rejected face is expected here (we handle it below) and must not reach the
// user's terminal.
std::mutex& openmesh_error_stream() {
  static std::mutex lock;
  static const bool silenced = [] {
    omerr().disable();
    return true;
  }();
  (void)silenced;
  return lock;
}

}  // namespace

std::vector<FaceRegion> changed_regions(const PartSurface& surface,
                                        const std::vector<uint8_t>& changed) {
  const size_t faces = surface.triangles.size();
  if (changed.size() != faces) return {};
  // Only the changed faces go into the half-edge mesh: adjacency between changed faces is all
  // the grouping needs, and a smaller mesh rejects fewer faces.
  HalfEdgeMesh mesh;
  std::vector<HalfEdgeMesh::VertexHandle> handle(surface.positions.size());
  std::vector<uint8_t> used(surface.positions.size(), 0);
  for (size_t f = 0; f < faces; ++f) {
    if (!changed[f]) continue;
    for (uint32_t v : surface.triangles[f]) used[v] = 1;
  }
  for (size_t v = 0; v < used.size(); ++v) {
    if (used[v]) {
      const Vec3& p = surface.positions[v];
      handle[v] = mesh.add_vertex(HalfEdgeMesh::Point(float(p.x()), float(p.y()), float(p.z())));
    }
  }
  std::vector<int32_t> face_of_handle;  // OpenMesh face index -> our face
  std::vector<uint32_t> rejected;
  {
    const std::lock_guard quiet(openmesh_error_stream());
    for (size_t f = 0; f < faces; ++f) {
      if (!changed[f]) continue;
      const auto& t = surface.triangles[f];
      const auto fh = mesh.add_face(handle[t[0]], handle[t[1]], handle[t[2]]);
      if (fh.is_valid()) {
        face_of_handle.resize(static_cast<size_t>(fh.idx()) + 1, -1);
        face_of_handle[static_cast<size_t>(fh.idx())] = static_cast<int32_t>(f);
      } else {
        rejected.push_back(static_cast<uint32_t>(f));
      }
    }
  }

  UnionFind sets(faces);
  for (const auto fh : mesh.faces()) {
    const int32_t f = face_of_handle[static_cast<size_t>(fh.idx())];
    for (const auto neighbour : fh.faces()) {
      const int32_t g = face_of_handle[static_cast<size_t>(neighbour.idx())];
      if (f >= 0 && g >= 0) sets.join(uint32_t(f), uint32_t(g));
    }
  }
  if (!rejected.empty()) {
    // A rejected face joins the changed faces it shares a vertex with: at each vertex, the first
    // changed face seen there stands for the others.
    std::vector<uint8_t> is_rejected(faces, 0);
    for (uint32_t f : rejected) is_rejected[f] = 1;
    std::vector<uint32_t> first_face(surface.positions.size(), UINT32_MAX);
    for (size_t f = 0; f < faces; ++f) {
      if (!changed[f]) continue;
      for (uint32_t v : surface.triangles[f]) {
        if (first_face[v] == UINT32_MAX) first_face[v] = uint32_t(f);
        const uint32_t g = first_face[v];
        if (is_rejected[f] || is_rejected[g]) sets.join(uint32_t(f), g);
      }
    }
  }

  std::vector<int32_t> region_of(faces, -1);
  std::vector<FaceRegion> regions;
  for (size_t f = 0; f < faces; ++f) {
    if (!changed[f]) continue;
    const uint32_t root = sets.find(uint32_t(f));
    if (region_of[root] < 0) {
      region_of[root] = static_cast<int32_t>(regions.size());
      regions.emplace_back();
    }
    regions[size_t(region_of[root])].faces.push_back(uint32_t(f));
  }
  std::stable_sort(regions.begin(), regions.end(), [](const FaceRegion& a, const FaceRegion& b) {
    return a.faces.size() > b.faces.size();
  });
  return regions;
}

}  // namespace meshlog
