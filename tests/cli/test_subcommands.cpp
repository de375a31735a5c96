// The subcommand table against everything that lists subcommands or options on its own (the
// usage texts, the bash and zsh completions), and the invocation every subcommand shares: git
// config (meshlog.*) and the pager reach diff, blame and check as they reach the log.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "cli/command.hpp"
#include "cli/read_args.hpp"
#include "cli/subcommands.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog;
using namespace meshlog::test;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string script(const std::string& name) {
  return read_text(fs::path(MESHLOG_SOURCE_DIR) / "git-integration" / name);
}

std::set<std::string> words_of(const std::string& text) {
  std::set<std::string> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) out.insert(w);
  return out;
}

// Every `--name`, `--no-name` and `-x` that a command's table accepts.
std::set<std::string> spellings(std::span<const Option> options) {
  std::set<std::string> out;
  for (const Option& o : options) {
    if (!o.name.empty()) out.insert("--" + std::string(o.name));
    if (o.negatable) out.insert("--no-" + std::string(o.name));
    if (o.short_name) out.insert(std::string("-") + o.short_name);
  }
  return out;
}

// The option names in a piece of zsh _arguments specs: each quoted spec or {a,b} brace list,
// without its leading (exclusions), up to the first character that is not part of a name.
std::set<std::string> zsh_options(const std::string& specs) {
  std::set<std::string> out;
  static const std::regex spec(R"('(\([^)]*\))?(-{1,2}[A-Za-z][A-Za-z-]*)|\{([^}]*)\})");
  static const std::regex name(R"(-{1,2}[A-Za-z][A-Za-z-]*)");
  for (std::sregex_iterator it(specs.begin(), specs.end(), spec), end; it != end; ++it) {
    if ((*it)[2].matched) out.insert((*it)[2]);
    std::string braces = (*it)[3];
    for (std::sregex_iterator n(braces.begin(), braces.end(), name); n != end; ++n)
      out.insert(n->str());
  }
  return out;
}

const Subcommand& subcommand(std::string_view name) {
  for (const Subcommand& sub : subcommands())
    if (sub.name == name) return sub;
  FAIL("no subcommand " << name);
  throw;
}

}  // namespace

TEST_CASE("subcommands: dispatch finds each name, anything else is the log", "[cli]") {
  for (const Subcommand& sub : subcommands()) {
    if (sub.name.empty()) continue;
    CHECK(&find_subcommand({std::string(sub.name), "x"}) == &sub);
    // One letter off: the typo hint names it.
    std::string typo(sub.name);
    typo.back() = typo.back() == 'x' ? 'y' : 'x';
    REQUIRE(nearest_subcommand(typo) != nullptr);
    CHECK(nearest_subcommand(typo)->name == sub.name);
  }
  CHECK(find_subcommand({"model.obj"}).name.empty());
  CHECK(find_subcommand({"--", "diff"}).name.empty());
  CHECK(find_subcommand({}).name.empty());
  CHECK(nearest_subcommand("model.obj") == nullptr);
}

TEST_CASE("subcommands: the usage texts name the table's subcommands and options", "[cli]") {
  std::string names;
  for (const Subcommand& sub : subcommands())
    if (!sub.name.empty()) names += (names.empty() ? "" : " | ") + std::string(sub.name);
  CHECK_THAT(std::string(kUsage), Catch::Contains("or: git meshlog (" + names + ") ..."));

  static const std::regex long_option(R"(--[a-z][a-z-]*)");
  for (const Subcommand& sub : subcommands()) {
    INFO("subcommand '" << sub.name << "'");
    const std::string usage = sub.usage;
    const std::set<std::string> accepted = spellings(sub.options);
    // Every option the usage mentions is accepted ...
    for (std::sregex_iterator it(usage.begin(), usage.end(), long_option), end; it != end; ++it)
      CHECK(accepted.count(it->str()) == 1);
    // ... and every option is in the usage: its long or --no- form, or its short form (-h
    // stands for --help too).
    for (const Option& o : sub.options) {
      if (o.name == "help") continue;
      std::vector<std::string> forms;
      if (!o.name.empty()) forms = {"--" + std::string(o.name), "--no-" + std::string(o.name)};
      if (o.short_name) forms.push_back(std::string("-") + o.short_name);
      bool named = false;
      for (const std::string& f : forms) named = named || usage.find(f) != std::string::npos;
      INFO("option --" << o.name << " / -" << o.short_name);
      CHECK(named);
    }
  }
}

TEST_CASE("completion: the bash lists are the option tables", "[cli]") {
  const std::string bash = script("git-meshlog.bash");
  std::smatch m;
  REQUIRE(std::regex_search(bash, m, std::regex(R"(__git_meshlog_subcommands="([^"]*)\")")));
  std::set<std::string> names;
  for (const Subcommand& sub : subcommands())
    if (!sub.name.empty()) names.insert(std::string(sub.name));
  CHECK(words_of(m[1]) == names);

  for (const Subcommand& sub : subcommands()) {
    std::string list = sub.name.empty() ? "log" : std::string(sub.name);
    INFO("__git_meshlog_" << list << "_opts");
    REQUIRE(std::regex_search(bash, m, std::regex("__git_meshlog_" + list + "_opts=\"([^\"]*)\"")));
    std::vector<std::string> table = completion_words(sub.options);
    std::set<std::string> expected(table.begin(), table.end());
    expected.erase("--help");  // _git_meshlog adds it to every list
    CHECK(words_of(m[1]) == expected);
  }
}

TEST_CASE("completion: the zsh specs are the option tables", "[cli]") {
  const std::string zsh = script("_git-meshlog");
  // The shared arrays (`name=(…)` on one line, or up to a line of its own `)`), spliced in where
  // a block names them.
  std::map<std::string, std::string> arrays;
  for (std::string name : {"cache_opts", "color_opts", "help_opts", "lfs_opts", "pager_opts"}) {
    size_t from = zsh.find(name + "=(");
    INFO(name);
    REQUIRE(from != std::string::npos);
    size_t open = from + name.size() + 2;
    size_t end = zsh[open] == '\n' ? zsh.find("\n  )", open) : zsh.find('\n', open);
    arrays["$" + name] = zsh.substr(open, end - open);
  }
  auto block_options = [&](std::string block) {
    for (const auto& [name, specs] : arrays)
      for (size_t at; (at = block.find(name)) != std::string::npos;)
        block.replace(at, name.size(), specs);
    return zsh_options(block);
  };
  for (const Subcommand& sub : subcommands()) {
    INFO("subcommand '" << sub.name << "'");
    std::string block;
    if (sub.name.empty()) {
      size_t from = zsh.rfind("_arguments -S");
      block = zsh.substr(from, zsh.find("&& ret=0", from) - from);
    } else {
      size_t from = zsh.find("      " + std::string(sub.name) + ")\n");
      REQUIRE(from != std::string::npos);
      block = zsh.substr(from, zsh.find(";;", from) - from);
    }
    CHECK(block_options(block) == spellings(sub.options));
  }

  // The subcommands, with the table's one-line summaries.
  for (const Subcommand& sub : subcommands()) {
    if (sub.name.empty()) continue;
    CHECK_THAT(zsh,
               Catch::Contains("'" + std::string(sub.name) + ":" + std::string(sub.summary) + "'"));
  }
  std::string pattern;
  for (const Subcommand& sub : subcommands())
    if (!sub.name.empty()) pattern += (pattern.empty() ? "" : "|") + std::string(sub.name);
  CHECK_THAT(zsh, Catch::Contains("[[ $words[2] == (" + pattern + ") ]]"));
}

TEST_CASE("invocation: diff, blame and check take meshlog.tolerance like the log", "[cli]") {
  // The top lifted by 0.2 in a model about 2.5 across: a move under the default tolerance
  // (1e-4 of the size), no change under meshlog.tolerance=0.2 (0.5 in file units).
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  repo.write("model.obj", table_obj({.top_lift = 0.2}));
  std::string lifted = repo.commit("top lifted");
  auto run = [&](const std::vector<std::string>& settings, std::vector<std::string> args) {
    for (auto it = settings.rbegin(); it != settings.rend(); ++it)
      args.insert(args.begin(), {"-c", *it});
    ProcessResult r = git_unchanged(repo.dir(), args);
    INFO(r.out << r.err);
    return r;
  };
  const std::vector<std::string> loose = {"meshlog.tolerance=0.2"};

  // diff --exit-code and check both exit 1 for a changed part, 0 for none, and say so.
  struct Case {
    std::vector<std::string> args;
    std::string changed, unchanged;
  };
  for (const Case& c :
       {Case{{"meshlog", "diff", "--exit-code", "HEAD~1:model.obj", "HEAD:model.obj"},
             "moved",
             "no part changed"},
        Case{{"meshlog", "check", "--against=HEAD~1", "--part=top", "model.obj"},
             "bad: ",
             "ok: "}}) {
    INFO(c.args[1]);
    ProcessResult strict = run({}, c.args);
    CHECK(strict.exit_code == 1);
    CHECK(contains(strict.out, c.changed));
    ProcessResult configured = run(loose, c.args);
    CHECK(configured.exit_code == 0);
    CHECK(contains(configured.out, c.unchanged));
  }
  // The command line wins over config.
  CHECK(run(loose, {"meshlog", "check", "--against=HEAD~1", "--part=top", "--tolerance=0.0001",
                    "model.obj"})
            .exit_code == 1);

  // blame: the top last changed in the lift, or never with the tolerance that hides it.
  const std::vector<std::string> blame = {"meshlog", "blame", "--color=never", "model.obj"};
  auto top_line = [](const std::string& out) {
    for (const std::string& line : split_lines(out))
      if (contains(line, "\"top\"")) return line;
    return std::string();
  };
  const std::string short_lifted = lifted.substr(0, 7);
  CHECK(contains(top_line(run({}, blame).out), short_lifted));
  std::string loose_top = top_line(run(loose, blame).out);
  CHECK(!loose_top.empty());
  CHECK(!contains(loose_top, short_lifted));
}

TEST_CASE("invocation: diff and blame page like the log", "[cli]") {
  // A pager starts only when stdout is a terminal: `script` gives the run one.
  if (run_process({"sh", "-c", "command -v script"}).exit_code != 0) {
    WARN("script (util-linux) is not installed: paging not checked");
    return;
  }
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  repo.write("model.obj", table_obj({.top_lift = 0.2}));
  repo.commit("top lifted");
  // `git meshlog <command> <options> <args>` on a terminal, its text as the terminal got it.
  auto on_terminal = [&](const std::string& command, const std::string& options,
                         const std::string& args, const std::vector<std::string>& env) {
    std::vector<std::string> all = git_env(repo.dir());
    all.push_back("GIT_PAGER=sed s/^/paged:/");
    all.insert(all.end(), env.begin(), env.end());
    // The binary itself: git would turn paging off for pager.meshlog=false before we ran.
    std::string line =
        shell_quote(MESHLOG_BINARY) + " " + command + " " + options + " --color=never " + args;
    ProcessResult r = run_process({"script", "-qec", line, "/dev/null"}, repo.dir(), all);
    INFO(line << "\n" << r.out << r.err);
    CHECK(r.exit_code == 0);
    return r.out;
  };
  const std::vector<std::string> no_paging = {
      "GIT_CONFIG_COUNT=1", "GIT_CONFIG_KEY_0=pager.meshlog", "GIT_CONFIG_VALUE_0=false"};
  for (const auto& [command, args] : {std::pair<std::string, std::string>{"", "model.obj"},
                                      {"blame", "model.obj"},
                                      {"diff", "HEAD~1:model.obj HEAD:model.obj"}}) {
    CHECK(contains(on_terminal(command, "", args, {}), "paged:"));
    CHECK(!contains(on_terminal(command, "--no-pager", args, {}), "paged:"));
    CHECK(!contains(on_terminal(command, "", args, no_paging), "paged:"));
    CHECK(contains(on_terminal(command, "--paginate", args, no_paging), "paged:"));
    CHECK(!contains(on_terminal(command, "--format=json", args, {}), "paged:"));
  }
}
