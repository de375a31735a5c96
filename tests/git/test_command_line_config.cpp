#include <catch2/catch.hpp>

#include "git/command_line_config.hpp"

namespace meshlog {

using Entries = std::vector<std::pair<std::string, std::string>>;

TEST_CASE("parse_config_parameters: both of git's spellings and its quoting", "[git]") {
  // git 2.39 writes 'key'='value'; git before 2.31 wrote 'key=value'.
  CHECK(parse_config_parameters("'color.ui'='never' 'Meshlog.Alpha'='5'") ==
        Entries{{"color.ui", "never"}, {"meshlog.alpha", "5"}});
  CHECK(parse_config_parameters("'core.pager=less -R'") == Entries{{"core.pager", "less -R"}});
  CHECK(parse_config_parameters("'core.pager'='it'\\''s'") == Entries{{"core.pager", "it's"}});
  CHECK(parse_config_parameters("'meshlog.compress'") == Entries{{"meshlog.compress", "true"}});
  CHECK(parse_config_parameters("") == Entries{});
  CHECK_FALSE(parse_config_parameters("'unterminated"));
  CHECK_FALSE(parse_config_parameters("bare=word"));
}

}  // namespace meshlog
