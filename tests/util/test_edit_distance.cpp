#include <catch2/catch.hpp>

#include "util/edit_distance.hpp"

using namespace meshlog;

TEST_CASE("edit_distance: typos of subcommands", "[util]") {
  CHECK(edit_distance("blame", "blame") == 0);
  CHECK(edit_distance("blam", "blame") == 1);
  CHECK(edit_distance("dif", "diff") == 1);
  CHECK(edit_distance("chekc", "check") == 2);
  CHECK(edit_distance("", "abc") == 3);
  // Past the limit the answer is limit + 1, however far apart the words are.
  CHECK(edit_distance("model.obj", "setup", 2) == 3);
}
