// MatchMemo: a frame pair's matching, remembered, must come back exactly and serve correspond as
// if it had matched the pair again; a list that is cut short, changed, or does not fit the frames
// it is asked for is refused.
#include <catch2/catch.hpp>

#include "analysis/correspond.hpp"
#include "analysis/make_keyframe.hpp"
#include "analysis/match_memo.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

namespace {

std::vector<Keyframe> table_history(SurfacePool& pool) {
  // The lamp added, then a leg removed: matches with and without a partner on both sides.
  return {make_keyframe(test::table_model(), {}, &pool),
          make_keyframe(test::table_model({.lamp = true}), {}, &pool),
          make_keyframe(test::table_model({.drop_leg = true, .lamp = true}), {}, &pool)};
}

void check_same(const Correspondence& a, const Correspondence& b) {
  REQUIRE(a.pred.size() == b.pred.size());
  for (size_t j = 0; j < a.pred.size(); ++j) {
    REQUIRE(a.pred[j].size() == b.pred[j].size());
    for (size_t c = 0; c < a.pred[j].size(); ++c) {
      CHECK(a.pred[j][c].frame == b.pred[j][c].frame);
      CHECK(a.pred[j][c].component == b.pred[j][c].component);
    }
  }
}

}  // namespace

TEST_CASE("match memo: entries come back exactly, and only whole lists", "[analysis][cache]") {
  FrameMatch plain{{1, -1, 0}, std::nullopt};
  Similarity turned;
  turned.rotation << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  turned.scale = 0.5;
  turned.translation = Vec3(1, 2, 3);
  FrameMatch across{{-1, 2}, turned};
  MatchMemo memo;
  memo.insert({1, 2}, 77, plain);
  memo.insert({3, 4}, 78, across);
  CHECK(!memo.encode({79}, true));  // no entry of that frame
  const std::string bytes = memo.encode({77, 78}, true).value();

  MatchMemo back;
  REQUIRE(back.decode(bytes));
  CHECK(back.size() == 2);
  CHECK(back.find({1, 2}).value().prev_of == plain.prev_of);
  CHECK(!back.find({1, 2}).value().model);
  const FrameMatch got = back.find({3, 4}).value();
  CHECK(got.prev_of == across.prev_of);
  REQUIRE(got.model);
  CHECK(got.model->rotation == turned.rotation);
  CHECK(got.model->scale == 0.5);
  CHECK(got.model->translation == turned.translation);
  CHECK(!back.find({1, 3}));
  // Entries read back are not new: nothing to store again.
  CHECK(!back.encode({77, 78}, true));

  for (size_t n = 0; n < bytes.size(); ++n) REQUIRE(!MatchMemo().decode(bytes.substr(0, n)));
  std::string changed = bytes;
  changed[changed.size() / 2] ^= 1;
  CHECK(!MatchMemo().decode(changed));
}

TEST_CASE("match memo: correspond takes remembered pairs, and matches them alike", "[analysis]") {
  SurfacePool pool;
  const std::vector<Keyframe> frames = table_history(pool);
  const Correspondence fresh = correspond(frames);
  MatchMemo memo;
  {
    UseMatchMemo use(&memo);
    check_same(correspond(frames), fresh);
  }
  CHECK(memo.size() == 2);  // one entry per frame pair

  // What correspond takes from the memo is what it uses: an entry swapped for the other pair's
  // (which has the right length only by chance) changes the result, and one that does not fit
  // the frames is not used.
  const uint64_t d0 = match_digest(frames[0]), d1 = match_digest(frames[1]),
                 d2 = match_digest(frames[2]);
  REQUIRE(d0 != 0);
  REQUIRE(d1 != d0);
  const MemoKey first = match_key(d1, d0, {}).value(), second = match_key(d2, d1, {}).value();
  FrameMatch none{std::vector<int32_t>(frames[1].components.size(), -1), std::nullopt};
  MatchMemo told;
  told.insert(first, d1, none);
  told.insert(second, d2, memo.find(second).value());
  {
    UseMatchMemo use(&told);
    const Correspondence c = correspond(frames);
    for (const Link& link : c.pred[1]) CHECK(!link.ok());  // as the memo said: all new
  }
  FrameMatch too_far{std::vector<int32_t>(frames[1].components.size(), 99), std::nullopt};
  MatchMemo broken;
  broken.insert(first, d1, too_far);
  broken.insert(second, d2, FrameMatch{{0}, std::nullopt});  // the wrong length
  {
    UseMatchMemo use(&broken);
    check_same(correspond(frames), fresh);
  }
}

TEST_CASE("match memo: a key changes with the frames and the options", "[analysis][cache]") {
  SurfacePool pool;
  const std::vector<Keyframe> frames = table_history(pool);
  const uint64_t d0 = match_digest(frames[0]), d1 = match_digest(frames[1]);
  CHECK(match_digest(frames[0]) == d0);
  const MemoKey base = match_key(d1, d0, {}).value();
  CHECK(!(match_key(d0, d1, {}).value() == base));
  CHECK(!(match_key(d1, d0, {.alpha = 0.5}).value() == base));
  CHECK(!(match_key(d1, d0, {.tolerance = 1e-3}).value() == base));
  Keyframe moved = frames[0];
  moved.components[0].parent = moved.components[0].parent == -1 ? 0 : -1;
  CHECK(match_digest(moved) != d0);
  // A keyframe whose surfaces nobody hashed (not built through a pool) is not remembered.
  const Keyframe unhashed = make_keyframe(test::table_model(), {});
  CHECK(match_digest(unhashed) == 0);
  CHECK(!match_key(match_digest(unhashed), d0, {}));
}
