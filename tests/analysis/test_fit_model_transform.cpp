// fit_model_transform on models whose transform, or the lack of one, is known by construction.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "analysis/compare_parts.hpp"
#include "analysis/comparison_memo.hpp"
#include "analysis/fit_model_transform.hpp"
#include "analysis/make_keyframe.hpp"
#include "analysis/surface_pool.hpp"
#include "support/mesh_builders.hpp"

using namespace meshlog;
using namespace meshlog::test;

namespace {

// Six boxes of different proportions at different places: no part is another's twin.
std::vector<Mesh> parts() {
  std::vector<Mesh> out;
  for (int i = 0; i < 6; ++i)
    out.push_back(box({4.0 * i, 1.5 * (i % 2), 0.5 * i}, {1 + 0.3 * i, 1.2, 0.6 + 0.1 * i}));
  return out;
}

Mesh model_of(const std::vector<Mesh>& pieces) {
  Mesh m;
  for (const Mesh& p : pieces) append(m, p);
  return m;
}

// Each component of `before` with the component of `after` nearest to where `map` takes it.
template <class Map>
std::vector<std::pair<uint32_t, uint32_t>> pairs_of(const Keyframe& before, const Keyframe& after,
                                                    const Map& map) {
  std::vector<std::pair<uint32_t, uint32_t>> out;
  for (uint32_t p = 0; p < before.components.size(); ++p) {
    uint32_t best = 0;
    for (uint32_t c = 1; c < after.components.size(); ++c)
      if ((after.components[c].centroid - map(before.components[p].centroid)).norm() <
          (after.components[best].centroid - map(before.components[p].centroid)).norm())
        best = c;
    out.push_back({p, best});
  }
  return out;
}

}  // namespace

TEST_CASE("fit_model_transform: a model turned and moved is one transform", "[analysis]") {
  const Mesh model = model_of(parts());
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.5, Vec3(0.2, 0.3, 1).normalized()).toRotationMatrix();
  const Vec3 shift(3, -2, 7);
  const Keyframe before = make_keyframe(model);
  const Keyframe after = make_keyframe(transform(model, turn, shift));
  const auto pairs = pairs_of(before, after, [&](const Vec3& x) { return Vec3(turn * x + shift); });
  const double tolerance = shape_tolerance(before.scale, 1e-4);
  const std::optional<Similarity> found = fit_model_transform(before, after, pairs, tolerance);
  REQUIRE(found);
  CHECK(found->rotation.isApprox(turn, 1e-6));
  CHECK(found->scale == Approx(1));
  CHECK((found->translation - shift).norm() < 1e-4);
}

TEST_CASE(
    "fit_model_transform: parts all reshaped in place are no transform, and cost no "
    "registration",
    "[analysis]") {
  // Every part halved about its own centre, as the wine rack's bottles were (f135748): each
  // pair's area implies a scale of 0.5, and each could be registered so, but no similarity of
  // scale 0.5 lays most parts where the new ones are. The memo sees every registration made.
  std::vector<Mesh> halved;
  for (const Mesh& p : parts()) {
    Vec3 centre = Vec3::Zero();
    for (const Vec3& v : p.positions) centre += v;
    centre /= double(p.positions.size());
    halved.push_back(transform(transform(p, Eigen::Matrix3d::Identity(), -centre),
                               0.5 * Eigen::Matrix3d::Identity(), centre));
  }
  SurfacePool pool;
  const Keyframe before = make_keyframe(model_of(parts()), {}, &pool);
  const Keyframe after = make_keyframe(model_of(halved), {}, &pool);
  const auto pairs = pairs_of(before, after, [](const Vec3& x) { return x; });
  const double tolerance = shape_tolerance(before.scale, 1e-4);
  ComparisonMemo memo;
  UseComparisonMemo use(&memo);
  CHECK(!fit_model_transform(before, after, pairs, tolerance));
  CHECK(memo.size() == 0);

  // The same model halved as a whole is a transform (registered, so remembered).
  const Keyframe whole = make_keyframe(
      transform(model_of(parts()), 0.5 * Eigen::Matrix3d::Identity(), Vec3::Zero()), {}, &pool);
  const auto whole_pairs = pairs_of(before, whole, [](const Vec3& x) { return Vec3(0.5 * x); });
  const std::optional<Similarity> found =
      fit_model_transform(before, whole, whole_pairs, tolerance);
  REQUIRE(found);
  CHECK(found->scale == Approx(0.5).epsilon(1e-6));
  CHECK(memo.size() > 0);
}
