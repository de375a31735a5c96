// End-to-end: the hostile and careless input of issue 11 — special files, sizes over the limit,
// names that would drive the terminal, importers that crash — through the real binary.
#include <fmt/format.h>
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>

#include "io/model_bytes.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "support/table_model.hpp"

using namespace meshlog::test;

namespace {

ProcessResult run_git_meshlog(const std::string& cwd, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {MESHLOG_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, cwd, git_env(cwd));
}

// An OBJ whose one part is named with the bytes of issue 11: an OSC that sets the window title,
// a BEL, and a CSI that clears the screen.
std::string evil_obj(double lift = 0) {
  return "o evil\x1b]0;TITLE\a\x1b[2J\nv 0 0 " + std::to_string(lift) + "\nv 1 0 " +
         std::to_string(lift) + "\nv 0 1 " + std::to_string(lift) + "\nf 1 2 3\n";
}

bool has_control_bytes(const std::string& text) {
  for (char c : text)
    if (c == '\x1b' || c == '\a') return true;
  return false;
}

}  // namespace

TEST_CASE("hostile: /dev/zero, a FIFO and a directory get a clear error at once", "[cli]") {
  TempDir dir;
  std::string fifo = dir.dir() + "/pipe.obj";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  for (const std::string& sub : {std::string("summary"), std::string("--no-index")}) {
    ProcessResult zero = run_git_meshlog(dir.dir(), {sub, "/dev/zero"});
    CHECK(zero.exit_code == 128);
    CHECK(zero.err == "fatal: cannot read '/dev/zero': not a regular file (a character device)\n");
    ProcessResult pipe = run_git_meshlog(dir.dir(), {sub, fifo});
    CHECK(pipe.exit_code == 128);
    CHECK(contains(pipe.err, "not a regular file (a FIFO)"));
    ProcessResult folder = run_git_meshlog(dir.dir(), {sub, dir.dir()});
    CHECK(folder.exit_code == 128);
    CHECK(contains(folder.err, "is a directory"));
  }
}

TEST_CASE("hostile: a file over the size limit names the limit and meshlog.maxSize", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  repo.git("config meshlog.maxSize 1k");
  ProcessResult small = run_git_meshlog(repo.dir(), {"model.obj"});
  INFO(small.out << small.err);
  CHECK(small.exit_code == 0);
  CHECK(contains(small.out,
                 "is over the size limit of 1 KiB; raise it with `git config "
                 "meshlog.maxSize "));
  ProcessResult summary = run_git_meshlog(repo.dir(), {"summary", "model.obj"});
  CHECK(contains(summary.out, "unreadable: "));
  CHECK(contains(summary.out, "over the size limit of 1 KiB"));
  repo.git("config meshlog.maxSize 10m");
  CHECK(contains(run_git_meshlog(repo.dir(), {"model.obj"}).out, "5 parts"));
  repo.git("config meshlog.maxSize lots");
  ProcessResult bad = run_git_meshlog(repo.dir(), {"model.obj"});
  CHECK(bad.exit_code == 128);
  CHECK(contains(bad.err, "bad config value 'lots' for 'meshlog.maxSize'"));
}

TEST_CASE("hostile: escape bytes in a part name reach no text output raw", "[cli]") {
  GitRepo repo;
  repo.write("model.obj", evil_obj());
  repo.commit("first");
  repo.write("model.obj", evil_obj(5));
  repo.commit("lift");
  for (std::vector<std::string> args : {std::vector<std::string>{"model.obj"},
                                        {"--oneline", "model.obj"},
                                        {"--timeline", "model.obj"},
                                        {"summary", "model.obj"},
                                        {"blame", "model.obj"},
                                        {"diff", "HEAD~1:model.obj", "HEAD:model.obj"}}) {
    ProcessResult r = run_git_meshlog(repo.dir(), args);
    INFO(args[0] << ": " << r.out << r.err);
    CHECK(r.exit_code == 0);
    CHECK_FALSE(has_control_bytes(r.out));
    CHECK_FALSE(has_control_bytes(r.err));
  }
  CHECK(contains(run_git_meshlog(repo.dir(), {"model.obj"}).out,
                 "\"evil\\x1b]0;TITLE\\x07\\x1b[2J\""));
  // JSON keeps its own escapes.
  ProcessResult json = run_git_meshlog(repo.dir(), {"--format=json", "model.obj"});
  CHECK(contains(json.out, "evil\\u001b]0;TITLE\\u0007\\u001b[2J"));
}

TEST_CASE("hostile: escape bytes in file names and folded part names reach no output raw",
          "[cli]") {
  // Issue 11 item 3, the paths left: the compressed --no-index view's step header, a folded line
  // ("2 × \"name\""), "restores the version of <file>", the unmerged-path line, check and errors.
  // Two triangles of one evil name, both lifted alike, fold into one line; four that stay put
  // keep it from being a move of the whole model.
  auto twins = [](double lift) {
    std::string obj = "o evil\x1b]0;TITLE\a\x1b[2J\n";
    for (double x : {0.0, 5.0})
      obj += fmt::format("v {} 0 {}\nv {} 0 {}\nv {} 1 {}\n", x, lift, x + 1, lift, x, lift);
    obj += "f 1 2 3\nf 4 5 6\no base\n";
    for (double x : {0.0, 3.0, 6.0, 9.0})
      obj += fmt::format("v {} 8 0\nv {} 8 0\nv {} 9 0\n", x, x + 2, x);
    return obj + "f 7 8 9\nf 10 11 12\nf 13 14 15\nf 16 17 18\n";
  };
  TempDir dir;
  const std::string a = write_file(dir, "a\x1b]0;T\a.obj", twins(0));
  const std::string b = write_file(dir, "b\x1b[2J.obj", twins(2));
  const std::string a2 = write_file(dir, "c\x1b[2J.obj", twins(0));
  const std::string broken = write_file(dir, "d\x1b[2J.obj", "v 0 0 0\nf 1 2 9\n");
  const std::string padded =
      write_file(dir, "e\x1b[2J.stl", binary_stl(cube_facets(box_cube())) + "\n");
  std::vector<std::vector<std::string>> runs = {
      {"--no-index", a, b, a2, broken},
      {"--no-index", "--oneline", a, b, a2},
      {"--no-index", "--stat", a, b, a2},
      {"--no-index", "--timeline", a, b, a2},
      {"--no-index", "--compress", a, b, a2},
      {"--no-index", "-v", padded},
      {"summary", a},
      {"summary", broken},
      {"diff", a, b},
      {"diff", a, broken},
      {"--no-index", std::string("missing\x1b[2J.obj")},
  };
  for (const auto& args : runs) {
    ProcessResult r = run_git_meshlog(dir.dir(), args);
    INFO(args[0] << " " << args[1] << ": " << r.out << r.err);
    CHECK(r.exit_code == (args[1].starts_with("missing") ? 128 : 0));
    CHECK_FALSE(has_control_bytes(r.out));
    CHECK_FALSE(has_control_bytes(r.err));
  }
  ProcessResult log = run_git_meshlog(dir.dir(), {"--no-index", "--color=never", a, b});
  CHECK(contains(log.out, "2 × \"evil\\x1b]0;TITLE\\x07\\x1b[2J\""));
  ProcessResult compressed = run_git_meshlog(dir.dir(), {"--no-index", "--compress", a, b});
  CHECK(contains(compressed.out, "a\\x1b]0;T\\x07.obj → "));
  ProcessResult oneline = run_git_meshlog(dir.dir(), {"--no-index", "--oneline", a, b, a2});
  CHECK(contains(oneline.out, "restores the version of "));
  ProcessResult unmerged =
      run_process({MESHLOG_BINARY, "diff", "m\x1b[2J.obj"}, dir.dir(), {"GIT_DIFF_PATH_COUNTER=1"});
  CHECK(unmerged.out == "* Unmerged path m\\x1b[2J.obj\n");

  // check, in a repository whose model path and part name carry the bytes.
  GitRepo repo;
  const std::string path = "m\x1b[2J.obj";
  repo.write(path, twins(0));
  repo.commit("first");
  repo.write(path, twins(2));
  repo.commit("lift");
  for (std::vector<std::string> args :
       {std::vector<std::string>{"check", "--against=HEAD~1", "--part=evil\x1b]0;TITLE\a\x1b[2J",
                                 path},
        {"check", "--against=HEAD~1", "--part=nothing", path},
        {"--color=never", path},
        {"blame", path}}) {
    ProcessResult r = run_git_meshlog(repo.dir(), args);
    INFO(args[0] << ": " << r.out << r.err);
    CHECK(r.exit_code != 139);
    CHECK_FALSE(has_control_bytes(r.out));
    CHECK_FALSE(has_control_bytes(r.err));
  }
}

TEST_CASE("hostile: a COLLADA that crashes Assimp is one unreadable frame", "[cli]") {
  // Issue 11: every command died of SIGSEGV (exit 139), `check` included, so bisect aborted.
  GitRepo repo;
  repo.write("model.dae", triangle_collada());
  repo.commit("good");
  repo.write("model.dae", triangle_collada("e"));
  repo.commit("crashes the importer");
  repo.write("model.dae", triangle_collada());
  repo.commit("good again");
  ProcessResult r = run_git_meshlog(repo.dir(), {"model.dae"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "the COLLADA importer crashed on this file"));
  ProcessResult json = run_git_meshlog(repo.dir(), {"--format=json", "model.dae"});
  CHECK(json.exit_code == 0);
  CHECK(count(json.out, "\"status\": \"ok\"") == 2);
  ProcessResult blame = run_git_meshlog(repo.dir(), {"blame", "model.dae"});
  CHECK(blame.exit_code == 0);
}

TEST_CASE("hostile: two different unreadable versions give different textconv lines", "[cli]") {
  TempDir dir;
  std::string a = write_file(dir, "a.obj", "v 0 0 0\nf 1 2 9\n");
  std::string b = write_file(dir, "b.obj", "v 0 0 1\nf 1 2 9\n");
  std::string pa =
      write_file(dir, "pa.obj",
                 "version https://git-lfs.github.com/spec/v1\noid sha256:" + std::string(64, 'a') +
                     "\nsize 1234\n");
  ProcessResult ra = run_git_meshlog(dir.dir(), {"summary", a});
  ProcessResult rb = run_git_meshlog(dir.dir(), {"summary", b});
  CHECK(contains(ra.out, "unreadable: 16 bytes, blob "));
  CHECK(ra.out != rb.out);
  ProcessResult rp = run_git_meshlog(dir.dir(), {"summary", pa});
  CHECK(contains(
      rp.out, "lfs-pointer: a Git LFS pointer (object " + std::string(12, 'a') + "…, 1234 bytes)"));
}

TEST_CASE("hostile: a padded binary STL is read, with a warning from summary", "[cli]") {
  TempDir dir;
  std::string stl =
      write_file(dir, "pad.stl", binary_stl(cube_facets(box_cube())) + std::string("\n"));
  ProcessResult r = run_git_meshlog(dir.dir(), {"summary", stl});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "parts 1"));
  CHECK(r.err == "warning: stl: 1 byte after the last of the 12 facets ignored\n");
}

TEST_CASE("hostile: a padded STL's warning is a frame field in JSON and a line with -v", "[cli]") {
  // Issue 11 item 6: the warning appeared only from summary; the log and its JSON said nothing.
  // A count of 0 before whole facets (a streaming exporter) is read from the length, also warned.
  GitRepo repo;
  const auto facets = cube_facets(box_cube());
  repo.write("pad.stl", binary_stl(facets) + std::string(50, '\0'));
  repo.commit("padded");
  repo.write("pad.stl", binary_stl(facets, "streamed", 0));
  repo.commit("count 0");
  repo.write("pad.stl", binary_stl(facets));
  repo.commit("clean");
  ProcessResult json = run_git_meshlog(repo.dir(), {"--format=json", "pad.stl"});
  INFO(json.out << json.err);
  REQUIRE(json.exit_code == 0);
  CHECK(count(json.out, "\"status\": \"ok\"") == 3);
  CHECK(
      contains(json.out, "\"warning\": \"stl: 50 bytes after the last of the 12 facets ignored\""));
  CHECK(contains(json.out,
                 "\"warning\": \"stl: the facet count is 0; read 12 facets from the length\""));
  CHECK(count(json.out, "\"warning\"") == 2);  // the clean version has none
  CHECK(json.err.empty());

  ProcessResult quiet = run_git_meshlog(repo.dir(), {"--color=never", "pad.stl"});
  CHECK(quiet.err.empty());
  ProcessResult verbose = run_git_meshlog(repo.dir(), {"--color=never", "-v", "pad.stl"});
  INFO(verbose.err);
  CHECK(verbose.exit_code == 0);
  CHECK(verbose.out == quiet.out);
  CHECK(count(verbose.err, "warning: ") == 2);
  CHECK(contains(verbose.err, "pad.stl: stl: 50 bytes after the last of the 12 facets ignored\n"));
  CHECK(
      contains(verbose.err, "pad.stl: stl: the facet count is 0; read 12 facets from the length"));

  TempDir dir;
  std::string stl = write_file(dir, "pad.stl", binary_stl(facets) + "\n");
  ProcessResult no_index = run_git_meshlog(dir.dir(), {"--no-index", "-v", "--format=json", stl});
  CHECK(contains(no_index.out,
                 "\"warning\": \"stl: 1 byte after the last of the 12 facets ignored\""));
  CHECK(contains(no_index.err, "warning: " + stl + ": stl: 1 byte after"));
}

TEST_CASE("hostile: git -c settings are honoured and validated like config files", "[cli]") {
  // Issue 11: `git -c color.ui=never` still coloured, `git -c meshlog.alpha=5` was accepted.
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  auto git_c = [&](const std::string& setting) {
    return run_process({"git", "-c", setting, "meshlog", "model.obj"}, repo.dir(),
                       git_env(repo.dir()));
  };
  ProcessResult bad = git_c("meshlog.alpha=5");
  CHECK(bad.exit_code == 128);
  CHECK(contains(bad.err, "bad config value '5' for 'meshlog.alpha'"));
  CHECK(contains(git_c("color.ui=always").out, "\x1b["));
  repo.git("config color.ui always");
  CHECK_FALSE(contains(git_c("color.ui=never").out, "\x1b["));
  ProcessResult small = git_c("meshlog.maxSize=1k");
  CHECK(contains(small.out, "over the size limit of 1 KiB"));
}

TEST_CASE("hostile: every subcommand takes git -c colour and meshlog.* like config files",
          "[cli]") {
  // Issue 11 item 7: only the log read color.* and meshlog.*; diff, blame, check and --no-index
  // ignored `git -c` (and the config files) for them.
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  repo.write("model.obj", table_obj({.top_lift = 0.2}));
  repo.commit("top lifted");
  auto git_c = [&](const std::vector<std::string>& settings, const std::vector<std::string>& args) {
    std::vector<std::string> argv = {"git"};
    for (const std::string& s : settings) argv.insert(argv.end(), {"-c", s});
    argv.push_back("meshlog");
    argv.insert(argv.end(), args.begin(), args.end());
    return run_process(argv, repo.dir(), git_env(repo.dir()));
  };
  const std::vector<std::string> diff = {"diff", "HEAD~1:model.obj", "HEAD:model.obj"};
  const std::vector<std::string> blame = {"blame", "model.obj"};
  TempDir dir;
  const std::string file = write_file(dir, "t.obj", table_obj());
  const std::vector<std::string> no_index = {"--no-index", file};
  for (const auto& args : {diff, blame, no_index}) {
    INFO(args[0]);
    CHECK(contains(git_c({"color.ui=always"}, args).out, "\x1b["));
    CHECK_FALSE(contains(git_c({"color.ui=always", "color.ui=never"}, args).out, "\x1b["));
    CHECK_FALSE(contains(git_c({"color.ui=always", "color.ui=false"}, args).out, "\x1b["));
    // The command line wins over config.
    std::vector<std::string> no_color = args;
    no_color.insert(no_color.begin() + 1, "--no-color");
    ProcessResult plain = git_c({"color.ui=always"}, no_color);
    CHECK(plain.exit_code == 0);
    CHECK_FALSE(contains(plain.out, "\x1b["));
    ProcessResult bad = git_c({"meshlog.alpha=5"}, args);
    CHECK(bad.exit_code == 128);
    CHECK(contains(bad.err, "bad config value '5' for 'meshlog.alpha'"));
    ProcessResult bad_color = git_c({"color.ui=sometimes"}, args);
    CHECK(bad_color.exit_code == 128);
    CHECK(contains(bad_color.err, "bad boolean config value 'sometimes' for 'color.ui'"));
  }
  // diff takes git diff's own key first, the others color.meshlog.
  CHECK(contains(git_c({"color.ui=never", "color.diff=always"}, diff).out, "\x1b["));
  CHECK_FALSE(contains(git_c({"color.ui=always", "color.diff=never"}, diff).out, "\x1b["));
  CHECK(contains(git_c({"color.ui=never", "color.meshlog=always"}, blame).out, "\x1b["));
  // check reads meshlog.alpha and meshlog.sigma as well, not meshlog.tolerance alone.
  for (const std::string key : {"meshlog.alpha", "meshlog.sigma"}) {
    ProcessResult r = git_c({key + "=5"}, {"check", "--against=HEAD~1", "--part=top", "model.obj"});
    CHECK(r.exit_code == 128);
    CHECK(contains(r.err, "bad config value '5' for '" + key + "'"));
  }
  // The same value from a config file is the same error.
  repo.git("config meshlog.tolerance 7");
  ProcessResult from_file = git_c({}, diff);
  CHECK(from_file.exit_code == 128);
  CHECK(contains(from_file.err, "bad config value '7' for 'meshlog.tolerance'"));
  CHECK(git_c({"meshlog.tolerance=0.001"}, diff).exit_code == 0);  // -c wins over the file
  ProcessResult check = git_c({}, {"check", "--against=HEAD~1", "--part=top", "model.obj"});
  CHECK(check.exit_code == 128);
  CHECK(contains(check.err, "bad config value '7' for 'meshlog.tolerance'"));
}

TEST_CASE("hostile: the smaller ones — --help without a page, a hint for --no-index", "[cli]") {
  TempDir dir;
  // No page under MANPATH: man would exit 16 with "No manual entry"; the usage is printed.
  ProcessResult help =
      run_process({MESHLOG_BINARY, "--help"}, dir.dir(), {"MANPATH=" + dir.dir(), "MANWIDTH=80"});
  CHECK(help.exit_code == 0);
  CHECK(contains(help.out, "usage: git meshlog"));
  // Outside a repository, an existing file gets the hint.
  write_file(dir, "a.obj", table_obj());
  ProcessResult outside = run_git_meshlog(dir.dir(), {"a.obj"});
  CHECK(outside.exit_code == 128);
  CHECK(contains(outside.err, "not a git repository"));
  CHECK(contains(outside.err,
                 "hint: to read files outside a repository, use `git meshlog "
                 "--no-index a.obj`"));
  CHECK_FALSE(contains(run_git_meshlog(dir.dir(), {"b.obj"}).err, "hint:"));
}

TEST_CASE("hostile: a committed symlink and a submodule get their own message", "[cli]") {
  // Issue 11: a symlink read as "no triangles", a submodule as "does not exist".
  GitRepo repo;
  repo.write("real.obj", table_obj());
  repo.commit("a table");
  std::filesystem::create_symlink("real.obj", repo.dir() + "/link.obj");
  repo.git("add link.obj");
  repo.commit("a link to it");
  ProcessResult link = run_git_meshlog(repo.dir(), {"--format=json", "link.obj"});
  INFO(link.out << link.err);
  CHECK(link.exit_code == 0);
  CHECK(contains(link.out, "\"status\": \"symlink\""));
  CHECK(contains(link.out, "a symbolic link to 'real.obj', not a model file"));
  repo.git("update-index --add --cacheinfo 160000," + std::string(40, '1') + ",sub");
  repo.commit("a submodule");
  ProcessResult sub = run_git_meshlog(repo.dir(), {"sub"});
  CHECK(sub.exit_code == 128);
  CHECK(contains(sub.err, "fatal: path 'sub' is a submodule"));
}

TEST_CASE("hostile: -n takes the newest readable version before the window as context", "[cli]") {
  // Issue 11: `-n 1` right after an LFS-pointer version showed the newest as "(first version)".
  GitRepo repo;
  repo.write("model.obj", table_obj());
  repo.commit("a table");
  repo.write("model.obj", "version https://git-lfs.github.com/spec/v1\noid sha256:" +
                              std::string(64, 'b') + "\nsize 99\n");
  repo.commit("an LFS pointer");
  repo.write("model.obj", table_obj({.lamp = true}));
  repo.commit("a lamp");
  ProcessResult r = run_git_meshlog(repo.dir(), {"--oneline", "-n", "1", "model.obj"});
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  std::vector<std::string> lines = split_lines(r.out);
  REQUIRE(lines.size() == 1);
  CHECK(contains(lines[0], "a lamp (+1 part)"));
}

TEST_CASE("hostile: two different LFS pointers show as a change through git diff", "[cli]") {
  // Issue 11: both converted to the same "unreadable: ..." text, so git diff showed nothing.
  GitRepo repo;
  repo.git("config diff.mesh.textconv 'git-meshlog summary'");
  repo.write(".gitattributes", "*.obj diff=mesh\n");
  auto pointer = [](char digit) {
    return "version https://git-lfs.github.com/spec/v1\noid sha256:" + std::string(64, digit) +
           "\nsize 1234\n";
  };
  repo.write("model.obj", pointer('a'));
  repo.commit("pointer a");
  repo.write("model.obj", pointer('b'));
  repo.commit("pointer b");
  ProcessResult r = run_process({"git", "diff", "HEAD~1", "HEAD", "--", "model.obj"}, repo.dir(),
                                git_env(repo.dir()));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK(contains(r.out, "-lfs-pointer: a Git LFS pointer (object " + std::string(12, 'a')));
  CHECK(contains(r.out, "+lfs-pointer: a Git LFS pointer (object " + std::string(12, 'b')));
}

TEST_CASE("hostile: summary and --no-index of a .gltf read the .bin beside it", "[cli]") {
  TempDir dir;
  write_file(dir, "tri.bin", triangle_buffer());
  std::string gltf = write_file(dir, "m.gltf", instanced_gltf("tri.bin"));
  ProcessResult summary = run_git_meshlog(dir.dir(), {"summary", gltf});
  INFO(summary.out << summary.err);
  CHECK(contains(summary.out, "parts 2"));
  ProcessResult no_index = run_git_meshlog(dir.dir(), {"--no-index", gltf});
  CHECK(contains(no_index.out, "2 parts"));
}
