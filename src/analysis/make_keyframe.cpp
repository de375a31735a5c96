// Based on: 3D Timeline (Doboš, Mitra, Steed 2014), §4 "Segmentation" and §4.1 "PCA-aligned
// bounding boxes", "Part-based hierarchy" and the self-similarity groups of eq. 2 (Fig. 4 (1)).
#include "analysis/make_keyframe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <tuple>

#include "analysis/connected_components.hpp"
#include "analysis/part_hierarchy.hpp"
#include "analysis/pca_box.hpp"
#include "analysis/self_similarity_groups.hpp"
#include "analysis/surface_pool.hpp"
#include "analysis/unit_exponent.hpp"
#include "analysis/weld_positions.hpp"
#include "util/hash.hpp"
#include "util/keep_freed_memory.hpp"
#include "util/parallel.hpp"

namespace meshlog {

namespace {

// Below this many triangles a keyframe is built on one thread: starting threads would cost more
// than the parts take (a history's versions are loaded on every core anyway).
constexpr size_t kParallelTriangles = 100000;

// Of the surface as a set of oriented triangles, independent of the order of the triangles and
// of the vertices (an exporter that writes the same facets in another order makes the same
// hash): the sum of one hash per triangle, each taken from its smallest corner on in winding
// order, over the exact bit patterns (-0.0 as 0.0).
uint64_t surface_hash(std::span<const Vec3> points,
                      std::span<const std::array<uint32_t, 3>> triangles) {
  const PartSurface surface{points, triangles};
  uint64_t sum = 0;
  for (size_t t = 0; t < triangles.size(); ++t) {
    const std::array<double, 9> corners = canonical_triangle(surface, t);
    sum += hash_bytes(corners.data(), sizeof corners);
  }
  return hash_bytes(&sum, sizeof sum, triangles.size());
}

// Room for the parts one thread builds: each part's points and triangles one after the other. A
// big model's parts go into one block, which has a mapping of its own on 2 MB pages
// (util/huge_pages.hpp): thousands of small arrays took fresh pages one fault at a time. A
// smaller model's parts each get a block of their own, from glibc's heap: one shared block
// kept there by a part or two would stay a hole that the next versions' buffers could not use.
// A part whose surface the pool has already gives its room to the next one, so a block's pages
// that are ever touched are those of the parts kept, and one part more.
class PartRoom {
 public:
  using Triangle = std::array<uint32_t, 3>;
  static size_t bytes_for(size_t points, size_t triangles) {
    const size_t bytes = points * sizeof(Vec3) + triangles * sizeof(Triangle);
    return (bytes + 7) & ~size_t{7};  // the next part's points start 8-aligned
  }
  // bytes: the sum of bytes_for over the parts to come.
  explicit PartRoom(size_t bytes) : shared_(bytes >= kOwnMappingBytes) {
    if (shared_) block_ = std::make_shared<Block>(bytes);
  }

  // Room for the next part, after the parts kept; valid until the next call.
  void take(size_t points, size_t triangles) {
    const size_t need = bytes_for(points, triangles);
    if (!shared_ && (!block_ || block_->size < need)) block_ = std::make_shared<Block>(need);
    std::byte* at = block_->bytes.get() + used_;
    points_ = std::span<Vec3>(reinterpret_cast<Vec3*>(at), points);
    triangles_ =
        std::span<Triangle>(reinterpret_cast<Triangle*>(at + points * sizeof(Vec3)), triangles);
    pending_ = need;
  }
  std::span<Vec3> points() const { return points_; }
  std::span<Triangle> triangles() const { return triangles_; }
  // The last part's room stays its own, kept alive by the surface.
  SurfaceData keep() {
    SurfaceData surface(block_, points_, triangles_);
    if (shared_)
      used_ += pending_;
    else
      block_.reset();
    pending_ = 0;
    return surface;
  }

 private:
  struct Block {
    explicit Block(size_t size) : bytes(new std::byte[std::max<size_t>(size, 1)]), size(size) {}
    std::unique_ptr<std::byte[]> bytes;  // not zeroed
    size_t size;
  };
  bool shared_;
  std::shared_ptr<Block> block_;
  size_t used_ = 0, pending_ = 0;
  std::span<Vec3> points_;
  std::span<Triangle> triangles_;
};

}  // namespace

std::array<double, 9> canonical_triangle(const PartSurface& surface, size_t t) {
  const auto& corner = surface.triangles[t];
  auto less = [&](uint32_t a, uint32_t b) {
    const Vec3& p = surface.positions[a];
    const Vec3& q = surface.positions[b];
    return std::tie(p.x(), p.y(), p.z()) < std::tie(q.x(), q.y(), q.z());
  };
  int first = 0;
  if (less(corner[1], corner[first])) first = 1;
  if (less(corner[2], corner[first])) first = 2;
  std::array<double, 9> out;
  for (int k = 0; k < 3; ++k) {
    const Vec3& p = surface.positions[corner[(first + k) % 3]];
    for (int d = 0; d < 3; ++d) out[3 * k + d] = p[d] + 0.0;  // -0 and +0 alike
  }
  return out;
}

Keyframe make_keyframe(const Mesh& mesh, const AnalysisOptions& options, SurfacePool* pool) {
  Keyframe frame;
  frame.names = mesh.names;
  if (mesh.triangles.empty() || mesh.positions.empty()) return frame;

  // A model far from ordinary sizes is analysed in a power-of-two unit of its own scale, so it
  // keeps its parts at 1e-160 and at 1e308 (unit_exponent.hpp); the exact scaling welds the same.
  frame.unit_exponent = unit_exponent(mesh.positions);
  std::vector<Vec3> rescaled;
  if (frame.unit_exponent != 0) {
    rescaled.reserve(mesh.positions.size());
    for (const Vec3& p : mesh.positions)
      rescaled.emplace_back(std::ldexp(p.x(), -frame.unit_exponent),
                            std::ldexp(p.y(), -frame.unit_exponent),
                            std::ldexp(p.z(), -frame.unit_exponent));
  }
  const std::span<const Vec3> unwelded =
      frame.unit_exponent != 0 ? std::span<const Vec3>(rescaled) : mesh.positions;
  // An indexed file (OBJ, PLY, OFF) shares its vertices already, so its weld is mostly empty:
  // sized for that, and nothing is copied when no two positions are equal. A soup (STL, 3 fresh
  // corners a triangle) holds ~6 copies of each vertex.
  const bool soup = mesh.positions.size() >= 3 * mesh.triangles.size();
  const size_t expected_unique = soup ? unwelded.size() / 6 : unwelded.size();
  // An indexed file's weld is nearly always empty, and then the components over its own vertices
  // are the answer: a big one's are found on another core while the weld runs.
  Weld weld;
  std::optional<Components> unwelded_parts;
  if (!soup && mesh.triangles.size() >= kParallelTriangles && max_threads() > 1) {
    parallel_for(2, [&](size_t k) {
      if (k == 0)
        weld = weld_positions(unwelded, expected_unique);
      else
        unwelded_parts = connected_components(unwelded, mesh.triangles);
    });
  } else {
    weld = weld_positions(unwelded, expected_unique);
  }
  constexpr uint32_t kOutOfRange = std::numeric_limits<uint32_t>::max();
  std::vector<std::array<uint32_t, 3>> welded_triangles;
  if (!weld.unchanged) {
    welded_triangles.reserve(mesh.triangles.size());
    for (const std::array<uint32_t, 3>& t : mesh.triangles) {
      std::array<uint32_t, 3>& w = welded_triangles.emplace_back();
      for (int k = 0; k < 3; ++k)  // an index past the positions: degenerate, not a crash
        w[k] = t[k] < weld.remap.size() ? weld.remap[t[k]] : kOutOfRange;
    }
  }
  // Unchanged, the mesh is its own weld; an index past the positions is degenerate there too.
  const std::span<const Vec3> positions = weld.unchanged ? unwelded : weld.positions;
  const std::span<const std::array<uint32_t, 3>> triangles =
      weld.unchanged ? std::span<const std::array<uint32_t, 3>>(mesh.triangles) : welded_triangles;
  Components parts = weld.unchanged && unwelded_parts ? std::move(*unwelded_parts)
                                                      : connected_components(positions, triangles);
  unwelded_parts.reset();
  const uint32_t count = parts.count;
  if (count == 0) return frame;

  // Bucket triangles by component (counting sort keeps file order within a part), then give each
  // part its own compact vertex numbering: a welded vertex belongs to exactly one part.
  std::vector<uint32_t> start(count + 1, 0);
  for (int32_t c : parts.triangle_component)
    if (c >= 0) ++start[c + 1];
  for (uint32_t c = 0; c < count; ++c) start[c + 1] += start[c];
  std::vector<uint32_t> order(start[count]);
  {
    std::vector<uint32_t> next(start.begin(), start.end() - 1);
    for (size_t f = 0; f < triangles.size(); ++f)
      if (parts.triangle_component[f] >= 0)
        order[next[parts.triangle_component[f]]++] = static_cast<uint32_t>(f);
  }
  parts = Components{};  // `order` says it all now; its memory is the parts' to come

  const bool named = !mesh.names.empty() && mesh.triangle_names.size() == mesh.triangles.size();
  // Parts are described on every core: a welded vertex belongs to exactly one part, so the
  // threads never share an entry of `local`, and each part's results go to its own slot.
  // Slices take every threads-th part, so big and small parts spread evenly.
  std::vector<uint32_t> local(positions.size(), kOutOfRange);
  frame.components.resize(count);
  frame.surfaces.resize(count);
  const size_t slices = triangles.size() >= kParallelTriangles ? max_threads() : 1;
  // Each part's vertices numbered in the order its triangles first name them, and counted.
  std::vector<uint32_t> point_count(count, 0);
  parallel_for(slices, [&](size_t slice) {
    for (size_t c = slice; c < count; c += slices) {
      uint32_t used = 0;
      for (uint32_t i = start[c]; i < start[c + 1]; ++i)
        for (uint32_t v : triangles[order[i]])
          if (local[v] == kOutOfRange) local[v] = used++;
      point_count[c] = used;
    }
  });
  parallel_for(slices, [&](size_t slice) {
    std::vector<uint32_t> name_count(named ? mesh.names.size() : 0, 0);
    size_t bytes = 0;
    for (size_t c = slice; c < count; c += slices)
      bytes += PartRoom::bytes_for(point_count[c], start[c + 1] - start[c]);
    PartRoom room(bytes);
    for (size_t c = slice; c < count; c += slices) {
      room.take(point_count[c], start[c + 1] - start[c]);
      const std::span<Vec3> points = room.points();
      const std::span<std::array<uint32_t, 3>> part_triangles = room.triangles();
      for (uint32_t i = start[c]; i < start[c + 1]; ++i) {
        std::array<uint32_t, 3> t = triangles[order[i]];
        for (uint32_t& v : t) {
          points[local[v]] = positions[v];
          v = local[v];
        }
        part_triangles[i - start[c]] = t;
      }
      const PcaBox box = pca_box(points, part_triangles);
      Component& part = frame.components[c];
      part.polygons = start[c + 1] - start[c];
      part.area = box.area;
      part.centroid = box.centroid;
      part.axes = box.axes;
      part.extents = box.extents;
      part.box_center = box.box_center;
      part.volume = box.volume;
      part.bounds_min = Vec3::Constant(std::numeric_limits<double>::infinity());
      part.bounds_max = -part.bounds_min;
      for (const Vec3& p : points) {
        part.bounds_min = part.bounds_min.cwiseMin(p);
        part.bounds_max = part.bounds_max.cwiseMax(p);
      }
      part.hash = surface_hash(points, part_triangles);
      if (!pool) {
        frame.surfaces[c] = std::make_shared<const SurfaceData>(room.keep());
      } else {
        // Unchanged parts are kept once over a history: the pool's, when it has this one.
        const PartSurface probe{points, part_triangles, surface_content(points, part_triangles)};
        if (!(frame.surfaces[c] = pool->find_equal(probe))) {
          SurfaceData surface = room.keep();
          surface.content = probe.content;
          frame.surfaces[c] = pool->intern(std::move(surface));
        }
      }
      if (named) {
        // The name with most triangles; ties go to the lowest name index.
        for (uint32_t i = start[c]; i < start[c + 1]; ++i) {
          const uint32_t name = mesh.triangle_names[order[i]];
          if (name < name_count.size()) ++name_count[name];
        }
        uint32_t best = 0;
        for (uint32_t i = start[c]; i < start[c + 1]; ++i) {
          const uint32_t name = mesh.triangle_names[order[i]];
          if (name >= name_count.size()) continue;
          if (part.name < 0 || name_count[name] > best ||
              (name_count[name] == best && static_cast<int32_t>(name) < part.name)) {
            best = name_count[name];
            part.name = static_cast<int32_t>(name);
          }
        }
        for (uint32_t i = start[c]; i < start[c + 1]; ++i) {
          const uint32_t name = mesh.triangle_names[order[i]];
          if (name < name_count.size()) name_count[name] = 0;
        }
      }
    }
  });
  // In part order, as min and max of -0.0 and 0.0 depend on which comes first.
  frame.bbox_min = Vec3::Constant(std::numeric_limits<double>::infinity());
  frame.bbox_max = -frame.bbox_min;
  for (const Component& part : frame.components) {
    frame.bbox_min = frame.bbox_min.cwiseMin(part.bounds_min);
    frame.bbox_max = frame.bbox_max.cwiseMax(part.bounds_max);
    frame.polygons += part.polygons;
  }
  frame.scale = (frame.bbox_max - frame.bbox_min).norm();
  // Order-independent: the sorted part hashes, so a file that lists its parts in another order
  // still restores an earlier version.
  std::vector<uint64_t> hashes;
  for (const Component& part : frame.components) hashes.push_back(part.hash);
  std::sort(hashes.begin(), hashes.end());
  frame.geometry_hash = hash_bytes(hashes.data(), hashes.size() * sizeof(uint64_t));

  const double tolerance = options.epsilon * frame.scale;
  const std::vector<int32_t> parents = part_hierarchy(frame.components, tolerance);
  const Groups groups = self_similarity_groups(frame.components, tolerance);
  for (uint32_t c = 0; c < count; ++c) {
    frame.components[c].parent = parents[c];
    frame.components[c].group = groups.group[c];
  }
  frame.groups = groups.count;
  return frame;
}

}  // namespace meshlog
