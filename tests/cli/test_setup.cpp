// End-to-end: `git meshlog setup [--global]` through the real git, and the git-integration/
// snippets and shell completion it stands for.
#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "cli/run_setup.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"

using namespace meshlog::test;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

size_t count_lines(const std::string& text, const std::string& line) {
  size_t n = 0;
  for (const std::string& l : split_lines(text)) n += l == line ? 1 : 0;
  return n;
}

// The environment of every run: the built binary first on PATH, the system config ignored, and
// HOME a scratch directory so the machine's global config can neither leak in nor be written.
// XDG_CONFIG_HOME empty counts as unset, for git and for setup. GIT_CONFIG_GLOBAL cannot be
// unset through run_process: when the test runs with one, it is pointed at the scratch HOME's
// ~/.gitconfig, so the expected file is the same either way.
std::vector<std::string> test_env(const std::string& home) {
  std::string bin_dir = fs::path(MESHLOG_BINARY).parent_path();
  const char* path = std::getenv("PATH");
  std::vector<std::string> env = {"PATH=" + bin_dir + ":" + (path ? path : "/usr/bin:/bin"),
                                  "GIT_CONFIG_NOSYSTEM=1", "HOME=" + home, "XDG_CONFIG_HOME="};
  if (std::getenv("GIT_CONFIG_GLOBAL") != nullptr)
    env.push_back("GIT_CONFIG_GLOBAL=" + (fs::path(home) / ".gitconfig").string());
  return env;
}

ProcessResult git_meshlog(const std::string& cwd, const std::string& home,
                          std::vector<std::string> args, std::vector<std::string> extra_env = {}) {
  args.insert(args.begin(), {"git", "meshlog"});
  std::vector<std::string> env = test_env(home);
  env.insert(env.end(), extra_env.begin(), extra_env.end());
  return run_process(args, cwd, env);
}

// Paths under root whose content changed, appeared or vanished between two hash_tree()s.
std::vector<std::string> changed_paths(const std::vector<std::pair<std::string, uint64_t>>& a,
                                       const std::vector<std::pair<std::string, uint64_t>>& b) {
  std::map<std::string, uint64_t> before(a.begin(), a.end()), after(b.begin(), b.end());
  std::vector<std::string> changed;
  for (const auto& [path, hash] : after) {
    auto it = before.find(path);
    if (it == before.end() || it->second != hash) changed.push_back(path);
  }
  for (const auto& [path, hash] : before) {
    if (after.count(path) == 0) changed.push_back(path);
  }
  std::sort(changed.begin(), changed.end());
  return changed;
}

}  // namespace

TEST_CASE("setup: twice in a repository leaves one copy of each setting", "[cli]") {
  GitRepo repo;
  TempDir home;
  repo.write("model.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  repo.commit("A triangle");
  auto before = hash_tree(repo.dir());

  ProcessResult first = git_meshlog(repo.dir(), home.dir(), {"setup"});
  INFO(first.out << first.err);
  REQUIRE(first.exit_code == 0);
  CHECK(contains(first.out, "added to .git/config: diff.mesh.textconv = git-meshlog summary\n"));
  CHECK(contains(first.out,
                 "added to .git/config: difftool.meshlog.cmd = git-meshlog diff "
                 "\"$LOCAL\" \"$REMOTE\"\n"));
  CHECK(contains(first.out, "added to .git/info/attributes: *.obj diff=mesh\n"));
  CHECK(contains(first.out, "added to .git/info/attributes: *.3DS diff=mesh\n"));
  CHECK(split_lines(first.out).size() ==
        meshlog::mesh_config_settings().size() + meshlog::mesh_attribute_lines().size());
  // Only the two files setup is about; the work tree, index and objects are untouched.
  CHECK(changed_paths(before, hash_tree(repo.dir())) ==
        std::vector<std::string>{".git/config", ".git/info/attributes"});

  auto after_first = hash_tree(repo.dir());
  ProcessResult second = git_meshlog(repo.dir(), home.dir(), {"setup"});
  INFO(second.out << second.err);
  REQUIRE(second.exit_code == 0);
  CHECK(second.out == "git-meshlog is already set up in .git/config and .git/info/attributes\n");
  CHECK(hash_tree(repo.dir()) == after_first);

  std::string config = read_text(fs::path(repo.dir()) / ".git/config");
  CHECK(count_lines(config, "\ttextconv = git-meshlog summary") == 1);
  CHECK(count_lines(config, "\tcachetextconv = true") == 1);
  std::string attributes = read_text(fs::path(repo.dir()) / ".git/info/attributes");
  for (const std::string& line : meshlog::mesh_attribute_lines()) {
    INFO(line);
    CHECK(count_lines(attributes, line) == 1);
  }

  // Real git reads back what libgit2 wrote, the difftool's quotes included.
  CHECK(repo.git("config --get diff.mesh.textconv") == "git-meshlog summary\n");
  CHECK(repo.git("config --get diff.mesh.cachetextconv") == "true\n");
  CHECK(repo.git("config --get difftool.meshlog.cmd") ==
        "git-meshlog diff \"$LOCAL\" \"$REMOTE\"\n");
  CHECK(repo.git("check-attr diff model.obj") == "model.obj: diff: mesh\n");
  CHECK(repo.git("check-attr diff Chair.STL") == "Chair.STL: diff: mesh\n");
  CHECK(repo.git("check-attr diff notes.txt") == "notes.txt: diff: unspecified\n");
}

TEST_CASE("setup: keeps the user's lines, adds the missing ones, replaces a different value",
          "[cli]") {
  GitRepo repo;
  TempDir home;
  repo.git("config diff.mesh.textconv cat");
  // A hand-written attributes file without its final newline: setup must not glue its first
  // line onto the user's last one.
  write_text(fs::path(repo.dir()) / ".git/info/attributes", "*.txt text\n*.obj diff=mesh");

  ProcessResult r = git_meshlog(repo.dir(), home.dir(), {"setup"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.out,
                 "changed in .git/config: diff.mesh.textconv = git-meshlog summary (was 'cat')\n"));
  CHECK(!contains(r.out, "*.obj diff=mesh\n"));
  CHECK(contains(r.out, "added to .git/info/attributes: *.OBJ diff=mesh\n"));

  std::string attributes = read_text(fs::path(repo.dir()) / ".git/info/attributes");
  CHECK(attributes.starts_with("*.txt text\n*.obj diff=mesh\n*.OBJ diff=mesh\n"));
  CHECK(count_lines(attributes, "*.obj diff=mesh") == 1);
  CHECK(repo.git("config --get-all diff.mesh.textconv") == "git-meshlog summary\n");
}

TEST_CASE("setup: --global writes the user's config and attributes file", "[cli]") {
  TempDir home, cwd;

  SECTION("default places: ~/.gitconfig and ~/.config/git/attributes") {
    ProcessResult first = git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"});
    INFO(first.out << first.err);
    REQUIRE(first.exit_code == 0);
    CHECK(contains(first.out, "added to ~/.gitconfig: diff.mesh.textconv = git-meshlog summary\n"));
    CHECK(contains(first.out, "added to ~/.config/git/attributes: *.obj diff=mesh\n"));
    ProcessResult second = git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"});
    CHECK(second.exit_code == 0);
    CHECK(second.out ==
          "git-meshlog is already set up in ~/.gitconfig and ~/.config/git/attributes\n");
    CHECK(fs::is_empty(cwd.dir()));

    // A repository of that user sees both through git's own lookup.
    GitRepo repo;
    auto env = test_env(home.dir());
    ProcessResult textconv =
        run_process({"git", "config", "--get", "diff.mesh.textconv"}, repo.dir(), env);
    INFO(textconv.err);
    CHECK(textconv.out == "git-meshlog summary\n");
    ProcessResult attr = run_process({"git", "check-attr", "diff", "model.ply"}, repo.dir(), env);
    CHECK(attr.out == "model.ply: diff: mesh\n");
    std::string attributes = read_text(fs::path(home.dir()) / ".config/git/attributes");
    CHECK(count_lines(attributes, "*.ply diff=mesh") == 1);
  }

  SECTION("core.attributesFile names the attributes file") {
    write_text(fs::path(home.dir()) / ".gitconfig", "[core]\n\tattributesFile = ~/my-attributes\n");
    ProcessResult r = git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"});
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(contains(r.out, "added to ~/my-attributes: *.glb diff=mesh\n"));
    CHECK(!fs::exists(fs::path(home.dir()) / ".config"));
    std::string config = read_text(fs::path(home.dir()) / ".gitconfig");
    CHECK(config.starts_with("[core]\n\tattributesFile = ~/my-attributes\n"));
  }

  SECTION("an empty GIT_CONFIG_GLOBAL means no global config, as for git: fatal") {
    ProcessResult r =
        git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"}, {"GIT_CONFIG_GLOBAL="});
    CHECK(r.exit_code == 128);
    CHECK(r.err.starts_with("fatal: GIT_CONFIG_GLOBAL is empty"));
    CHECK(fs::is_empty(home.dir()));
  }

  SECTION("a malformed global config is fatal and nothing is written") {
    write_text(fs::path(home.dir()) / ".gitconfig", "[diff\n");
    auto before = hash_tree(home.dir());
    ProcessResult r = git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"});
    INFO(r.out << r.err);
    CHECK(r.exit_code == 128);
    CHECK(r.err.starts_with("fatal: "));
    CHECK(contains(r.err, ".gitconfig"));
    CHECK(r.out.empty());
    CHECK(hash_tree(home.dir()) == before);
  }
}

TEST_CASE("setup: outside a repository without --global is fatal", "[cli]") {
  TempDir home, cwd;
  ProcessResult r = git_meshlog(cwd.dir(), home.dir(), {"setup"});
  CHECK(r.exit_code == 128);
  CHECK(r.err == "fatal: not a git repository (or any of the parent directories): .git\n");
  CHECK(fs::is_empty(cwd.dir()));
  CHECK(fs::is_empty(home.dir()));
}

TEST_CASE("setup: bad arguments are usage errors with the usage", "[cli]") {
  GitRepo repo;
  TempDir home;
  auto before = hash_tree(repo.dir());
  for (const std::string& bad : {"--bogus", "extra", "-x"}) {
    INFO(bad);
    ProcessResult r = git_meshlog(repo.dir(), home.dir(), {"setup", bad});
    CHECK(r.exit_code == 129);
    CHECK(r.err.starts_with("error: "));
    CHECK(contains(r.err, "'" + bad + "'"));
    CHECK(contains(r.err, "\n\nusage: git meshlog setup [--global]\n"));
    CHECK(r.out.empty());
  }
  ProcessResult help = git_meshlog(repo.dir(), home.dir(), {"setup", "-h"});
  CHECK(help.exit_code == 0);
  CHECK(help.out == meshlog::kSetupUsage);
  CHECK(hash_tree(repo.dir()) == before);
}

TEST_CASE("setup: the git-integration snippets list exactly what setup writes", "[cli]") {
  fs::path dir = fs::path(MESHLOG_SOURCE_DIR) / "git-integration";

  std::vector<std::string> attribute_lines;
  for (const std::string& line : split_lines(read_text(dir / "gitattributes"))) {
    if (!line.empty() && line[0] != '#') attribute_lines.push_back(line);
  }
  CHECK(attribute_lines == meshlog::mesh_attribute_lines());

  // git itself parses the snippet, so its quoting is checked as git reads it.
  ProcessResult list =
      run_process({"git", "config", "--file", (dir / "gitconfig").string(), "--list"});
  REQUIRE(list.exit_code == 0);
  std::vector<std::string> expected;
  for (const auto& setting : meshlog::mesh_config_settings())
    expected.push_back(setting.key + "=" + setting.value);
  CHECK(split_lines(list.out) == expected);
}

TEST_CASE("completion: bash and zsh scripts parse, bash completes through git's completion",
          "[cli]") {
  fs::path dir = fs::path(MESHLOG_SOURCE_DIR) / "git-integration";
  std::string bash_script = (dir / "git-meshlog.bash").string();
  ProcessResult syntax = run_process({"bash", "-n", bash_script});
  INFO(syntax.err);
  CHECK(syntax.exit_code == 0);

  if (run_process({"sh", "-c", "command -v zsh"}).exit_code == 0) {
    ProcessResult zsh = run_process({"zsh", "-n", (dir / "_git-meshlog").string()});
    INFO(zsh.err);
    CHECK(zsh.exit_code == 0);
  } else {
    WARN("zsh is not installed: _git-meshlog not parsed");
  }

  const std::string git_completion = "/usr/share/bash-completion/completions/git";
  if (!fs::exists(git_completion)) {
    WARN("bash-completion is not installed: completion results not checked");
    return;
  }
  TempDir cwd;
  write_text(fs::path(cwd.dir()) / "model.obj", "");
  write_text(fs::path(cwd.dir()) / "Chair.STL", "");
  write_text(fs::path(cwd.dir()) / "notes.txt", "");
  // Completes one command line the way bash does when Tab is pressed at its end, and prints
  // COMPREPLY one word a line, with any trailing space git's helpers add removed.
  std::string harness = "source " + shell_quote(git_completion) + " && source " +
                        shell_quote(bash_script) + "\n" +
                        R"(line="$1"
COMP_LINE="$line"; COMP_POINT=${#line}
read -ra COMP_WORDS <<<"$line"
[[ "$line" == *" " ]] && COMP_WORDS+=("")
COMP_CWORD=$(( ${#COMP_WORDS[@]} - 1 ))
COMPREPLY=()
__git_wrap__git_main
for w in "${COMPREPLY[@]}"; do printf '%s\n' "${w% }"; done
)";
  auto complete = [&](const std::string& line) {
    ProcessResult r = run_process({"bash", "-c", harness, "complete", line}, cwd.dir(),
                                  {"HOME=" + cwd.dir(), "GIT_CONFIG_NOSYSTEM=1"});
    INFO(line << "\n" << r.err);
    CHECK(r.exit_code == 0);
    return split_lines(r.out);
  };
  auto has = [](const std::vector<std::string>& words, const std::string& word) {
    return std::find(words.begin(), words.end(), word) != words.end();
  };

  CHECK(has(complete("git meshlog --onel"), "--oneline"));
  auto subcommands = complete("git meshlog di");
  CHECK(has(subcommands, "diff"));
  CHECK(subcommands.size() == 1);
  CHECK(has(complete("git meshlog s"), "setup"));
  CHECK(has(complete("git meshlog s"), "summary"));
  CHECK(complete("git meshlog setup --g") == std::vector<std::string>{"--global"});
  CHECK(has(complete("git meshlog setup --"), "--no-global"));
  CHECK(has(complete("git meshlog check --ag"), "--against="));
  for (const char* command : {"git meshlog --lfs", "git meshlog blame --lfs",
                              "git meshlog check --lfs", "git meshlog diff --lfs"})
    CHECK(complete(command) == std::vector<std::string>{"--lfs-fetch"});
  CHECK(has(complete("git meshlog diff --format="), "json"));
  auto models = complete("git meshlog diff ");
  CHECK(has(models, "model.obj"));
  CHECK(has(models, "Chair.STL"));
  CHECK(!has(models, "notes.txt"));
  CHECK(!has(models, "diff"));  // subcommands only right after `meshlog`
}

TEST_CASE("setup: a user's own attribute for a pattern is left alone, with a warning", "[cli]") {
  // Issue 11: `*.obj diff=mesh` appended after the user's `*.obj -diff` silently overrode it.
  GitRepo repo;
  TempDir home;
  write_text(fs::path(repo.dir()) / ".git/info/attributes", "*.obj -diff\n");
  ProcessResult r = git_meshlog(repo.dir(), home.dir(), {"setup"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(contains(r.err, "warning: .git/info/attributes already has '*.obj -diff'; left alone"));
  std::string attributes = read_text(fs::path(repo.dir()) / ".git/info/attributes");
  CHECK(count_lines(attributes, "*.obj diff=mesh") == 0);
  CHECK(count_lines(attributes, "*.OBJ diff=mesh") == 1);
}

TEST_CASE("setup --global: a failure half way writes neither file", "[cli]") {
  // Issue 11: when the attributes file could not be written, ~/.gitconfig already had been.
  TempDir home, cwd;
  fs::create_directories(fs::path(home.dir()) / ".config/git/attributes");  // a folder
  auto before = hash_tree(home.dir());
  ProcessResult r = git_meshlog(cwd.dir(), home.dir(), {"setup", "--global"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 128);
  CHECK(contains(r.err, "not a regular file"));
  CHECK(hash_tree(home.dir()) == before);
  CHECK_FALSE(fs::exists(fs::path(home.dir()) / ".gitconfig"));
}
