#include "analysis/changed_regions.hpp"

#include <catch2/catch.hpp>
#include <vector>

#include "util/parallel.hpp"

using namespace meshlog;

namespace {

// Two triangles sharing the edge 1-2, a third face on that same edge (OpenMesh rejects it as a
// complex edge and reports it on its error stream), and a triangle apart from them.
struct Fan {
  std::vector<Vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0},
                                 {0.5, 0.5, 1}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}};
  std::vector<std::array<uint32_t, 3>> triangles = {{0, 1, 2}, {1, 3, 2}, {1, 2, 4}, {5, 6, 7}};
  PartSurface surface() const { return {positions, triangles, 0}; }
};

std::vector<std::vector<uint32_t>> faces_of(const std::vector<FaceRegion>& regions) {
  std::vector<std::vector<uint32_t>> out;
  for (const FaceRegion& r : regions) out.push_back(r.faces);
  return out;
}

}  // namespace

TEST_CASE("changed_regions: a rejected face joins the region it touches, on every thread alike",
          "[analysis]") {
  const Fan fan;
  const std::vector<uint8_t> changed(fan.triangles.size(), 1);
  const std::vector<std::vector<uint32_t>> expected = {{0, 1, 2}, {3}};
  CHECK(faces_of(changed_regions(fan.surface(), changed)) == expected);

  // The analysis calls it from every core at once (detect_operations), each call making OpenMesh
  // report the rejected face; scripts/test-tsan.sh runs this to see that nothing is shared.
  std::vector<std::vector<std::vector<uint32_t>>> results(64);
  set_max_threads(4);
  parallel_for(results.size(), [&](size_t i) {
    results[i] = faces_of(changed_regions(fan.surface(), changed));
  });
  set_max_threads(0);
  for (const auto& r : results) CHECK(r == expected);
}
