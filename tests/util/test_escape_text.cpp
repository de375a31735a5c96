#include <catch2/catch.hpp>

#include "util/escape_text.hpp"

namespace meshlog {

TEST_CASE("escape_text: the OBJ name of issue 11 cannot set the title or clear the screen",
          "[util]") {
  CHECK(escape_text("evil\x1b]0;TITLE\a\x1b[2J") == "evil\\x1b]0;TITLE\\x07\\x1b[2J");
}

TEST_CASE("escape_text: plain text and UTF-8 names pass unchanged", "[util]") {
  CHECK(escape_text("table_top_48") == "table_top_48");
  CHECK(escape_text("Stuhl \xc3\xbc \xe2\x86\x92 \xf0\x9f\xaa\x91") ==
        "Stuhl \xc3\xbc \xe2\x86\x92 \xf0\x9f\xaa\x91");
}

TEST_CASE("escape_text: controls, DEL, C1 and broken UTF-8 are written out", "[util]") {
  CHECK(escape_text("a\tb\nc\rd") == "a\\tb\\nc\\rd");
  CHECK(escape_text(std::string("nul\0!", 5)) == "nul\\x00!");
  CHECK(escape_text("del\x7f") == "del\\x7f");
  CHECK(escape_text("csi\xc2\x9b") == "csi\\u009b");  // U+009B, the 8-bit CSI
  CHECK(escape_text("lone\x9b[2J") == "lone\\x9b[2J");
  CHECK(escape_text("cut\xe2\x86") == "cut\\xe2\\x86");
  CHECK(escape_text("overlong\xc0\xaf") == "overlong\\xc0\\xaf");
}

}  // namespace meshlog
