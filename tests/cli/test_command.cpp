// parse_command: the log's options as they reach Command.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "cli/command.hpp"

using namespace meshlog;

TEST_CASE("parse_command: every on/off option, its --no- form and its short form", "[cli]") {
  auto parse = [](std::vector<std::string> args) {
    args.push_back("m.obj");
    return parse_command(args);
  };
  const Command defaults = parse({});
  CHECK(!defaults.reverse);
  CHECK(!defaults.full_history);
  CHECK(!defaults.first_parent);
  CHECK(!defaults.graph);
  CHECK(defaults.follow);
  CHECK(!defaults.quiet);
  CHECK(!defaults.verbose);

  const Command on = parse({"--reverse", "--full-history", "--first-parent", "--graph", "--follow",
                            "--quiet", "--verbose"});
  CHECK((on.reverse && on.full_history && on.first_parent && on.graph && on.follow && on.quiet &&
         on.verbose));
  const Command short_forms = parse({"-q", "-v"});
  CHECK((short_forms.quiet && short_forms.verbose));
  // The last one wins, as in git.
  const Command off = parse({"--reverse", "--no-reverse", "--graph", "--no-graph", "--no-follow",
                             "-q", "--no-quiet", "-v", "--no-verbose", "--full-history",
                             "--no-full-history", "--first-parent", "--no-first-parent"});
  CHECK((!off.reverse && !off.graph && !off.follow && !off.quiet && !off.verbose &&
         !off.full_history && !off.first_parent));
  // Not a switch: a misspelling stays an error.
  CHECK_THROWS(parse({"--no-graphs"}));
  CHECK_THROWS(parse({"--reversed"}));
}
