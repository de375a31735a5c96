#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "git/lfs.hpp"
#include "support/git_repo.hpp"
#include "support/lfs_fixture.hpp"
#include "util/sha256.hpp"

namespace meshlog {
namespace {

namespace fs = std::filesystem;

const std::string kModel = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

// A stand-in for git that appends its arguments, one per line and a "--" line after each call,
// to <dir>/calls, then runs `body` (so fetching is tested without git-lfs or a server).
std::string write_fake_git(const std::string& dir, const std::string& body = "exit 0") {
  std::string path = dir + "/fake-git";
  std::ofstream(path) << "#!/bin/sh\nfor a in \"$@\"; do printf '%s\\n' \"$a\"; done >> '" << dir
                      << "/calls'\necho -- >> '" << dir << "/calls'\n"
                      << body << "\n";
  chmod(path.c_str(), 0755);
  return path;
}

std::vector<std::string> fake_calls(const std::string& dir) {
  std::ifstream in(dir + "/calls");
  std::stringstream text;
  text << in.rdbuf();
  return test::split_lines(text.str());
}

TEST_CASE("parse_lfs_pointer: reads pointers and nothing else", "[git]") {
  std::optional<LfsPointer> p = parse_lfs_pointer(test::lfs_pointer(kModel));
  REQUIRE(p);
  CHECK(p->oid == sha256_hex(kModel));
  CHECK(p->size == kModel.size());
  CHECK_FALSE(p->extensions);
  // Windows line ends, as a checkout with autocrlf may leave them.
  std::string crlf =
      "version https://git-lfs.github.com/spec/v1\r\noid sha256:" + sha256_hex(kModel) +
      "\r\nsize 32\r\n";
  CHECK(parse_lfs_pointer(crlf));

  CHECK_FALSE(parse_lfs_pointer(kModel));
  CHECK_FALSE(parse_lfs_pointer(""));
  // Only the version line: not a complete pointer.
  CHECK_FALSE(parse_lfs_pointer("version https://git-lfs.github.com/spec/v1\n"));
  // A large file that merely starts like a pointer is real content.
  CHECK_FALSE(parse_lfs_pointer(test::lfs_pointer(kModel) + std::string(2000, 'x')));
  CHECK_FALSE(parse_lfs_pointer("version https://git-lfs.github.com/spec/v10\noid x\nsize 1\n"));
  // An oid that is not 64 lowercase hex digits, or a size that is not a number.
  CHECK_FALSE(
      parse_lfs_pointer("version https://git-lfs.github.com/spec/v1\noid sha256:abc\n"
                        "size 1\n"));
  CHECK_FALSE(parse_lfs_pointer("version https://git-lfs.github.com/spec/v1\noid sha256:" +
                                sha256_hex(kModel) + "\nsize 12x\n"));
  // Extensions (spec: "ext-<n>-<name> sha256:<oid>" lines before oid) are recognised.
  std::optional<LfsPointer> ext = parse_lfs_pointer(
      "version https://git-lfs.github.com/spec/v1\next-0-foo sha256:" + sha256_hex("x") +
      "\noid sha256:" + sha256_hex(kModel) + "\nsize 32\n");
  REQUIRE(ext);
  CHECK(ext->extensions);
}

TEST_CASE("lfs_store: .git/lfs/objects, lfs.storage, a linked worktree's common dir", "[git]") {
  test::GitRepo repo;
  repo.write("m.obj", kModel);
  repo.commit("A model");
  auto store_of = [](const std::string& dir) {
    return lfs_store(open_repository(dir, GitEnvironment{})).object_dirs;
  };
  CHECK(store_of(repo.dir()) == std::vector<std::string>{repo.dir() + "/.git/lfs/objects"});

  // A linked worktree has its own git dir but shares the common one, and so the store.
  test::TempDir outside;
  std::string linked = outside.dir() + "/linked";
  repo.git("worktree add -q " + test::shell_quote(linked));
  CHECK(store_of(linked) == std::vector<std::string>{repo.dir() + "/.git/lfs/objects"});

  // lfs.storage: relative to the common git dir (from the linked worktree too), or absolute.
  repo.git("config lfs.storage elsewhere/store");
  CHECK(store_of(linked) == std::vector<std::string>{repo.dir() + "/.git/elsewhere/store/objects"});
  repo.git("config lfs.storage " + test::shell_quote(outside.dir() + "/shared-lfs"));
  CHECK(store_of(repo.dir()) == std::vector<std::string>{outside.dir() + "/shared-lfs/objects"});
}

TEST_CASE("lfs_store: a repository borrowing objects reads the lender's LFS store", "[git]") {
  // `git clone --reference` (or -s) leaves objects/info/alternates; git-lfs then also looks in
  // <lender's .git>/lfs/objects. The alternates file is written by hand: that is all it is.
  test::GitRepo lender, borrower;
  std::ofstream(borrower.dir() + "/.git/objects/info/alternates")
      << lender.dir() << "/.git/objects\n";
  LfsStore store = lfs_store(open_repository(borrower.dir(), GitEnvironment{}));
  REQUIRE(store.object_dirs.size() == 2);
  CHECK(store.object_dirs[1] == lender.dir() + "/.git/lfs/objects");
  test::store_lfs_object(lender.dir() + "/.git/lfs/objects", kModel);
  LfsObject object = read_lfs_object(store, *parse_lfs_pointer(test::lfs_pointer(kModel)));
  CHECK(object.bytes == kModel);
}

TEST_CASE("read_lfs_object: the object when its size and SHA-256 are the pointer's", "[git]") {
  test::TempDir dir;
  LfsStore store{{dir.dir() + "/objects"}};
  LfsPointer pointer = *parse_lfs_pointer(test::lfs_pointer(kModel));

  LfsObject missing = read_lfs_object(store, pointer);
  CHECK_FALSE(missing.bytes);
  CHECK(missing.problem == "its object is not in the local LFS store");
  CHECK_FALSE(lfs_object_present(store, pointer));

  std::string path = test::store_lfs_object(dir.dir() + "/objects", kModel);
  CHECK(path == dir.dir() + "/objects/" + pointer.oid.substr(0, 2) + "/" +
                    pointer.oid.substr(2, 2) + "/" + pointer.oid);
  CHECK(lfs_object_present(store, pointer));
  CHECK(read_lfs_object(store, pointer).bytes == kModel);
  CHECK_FALSE(read_lfs_object(store, pointer, 10).bytes);  // over max_bytes: refused

  // An interrupted download: the right name, fewer bytes.
  std::ofstream(path, std::ios::binary) << kModel.substr(0, 10);
  CHECK_FALSE(lfs_object_present(store, pointer));
  LfsObject partial = read_lfs_object(store, pointer);
  CHECK_FALSE(partial.bytes);
  CHECK(partial.problem.find("has 10 bytes, the pointer says 32") != std::string::npos);

  // Same size, other bytes: present by size, refused by the hash.
  std::string damaged = kModel;
  damaged[0] = 'w';
  std::ofstream(path, std::ios::binary) << damaged;
  CHECK(lfs_object_present(store, pointer));
  LfsObject bad = read_lfs_object(store, pointer);
  CHECK_FALSE(bad.bytes);
  CHECK(bad.problem.find("damaged") != std::string::npos);

  pointer.extensions = true;
  CHECK(read_lfs_object(store, pointer).problem.find("extensions") != std::string::npos);
}

TEST_CASE("blob_lfs_pointer: pointer blobs only, larger blobs are not read", "[git]") {
  test::GitRepo repo;
  repo.write("p.obj", test::lfs_pointer(kModel));
  repo.write("big.obj", std::string(5000, 'v'));
  repo.commit("Two files");
  Repository r = open_repository(repo.dir(), GitEnvironment{});
  auto blob = [&](const char* path) {
    std::string id = repo.git(std::string("rev-parse HEAD:") + path);
    return id.substr(0, 40);
  };
  std::optional<LfsPointer> p = blob_lfs_pointer(r, blob("p.obj"));
  REQUIRE(p);
  CHECK(p->oid == sha256_hex(kModel));
  CHECK_FALSE(blob_lfs_pointer(r, blob("big.obj")));
}

TEST_CASE("lfs_fetch: one git lfs fetch per path, for exactly the versions given", "[git]") {
  test::GitRepo repo;
  repo.write("m.obj", kModel);
  std::string c1 = repo.commit("One");
  repo.write("m.obj", kModel + "v 2 2 2\n");
  std::string c2 = repo.commit("Two");
  Repository r = open_repository(repo.dir(), GitEnvironment{});
  test::TempDir fake;
  LfsFetchOptions options;
  options.git = write_fake_git(fake.dir());

  // A path with a list separator, a bracket and spaces must match only itself.
  CHECK(lfs_fetch(r, {{c2, "m.obj"}, {c1, "m.obj"}, {c2, "m.obj"}, {c1, "a,b [1].obj"}}, options) ==
        "");
  std::vector<std::string> base = {"--git-dir=" + r.git_dir,
                                   "--work-tree=" + r.workdir,
                                   "-c",
                                   "lfs.fetchrecentalways=false",
                                   "lfs",
                                   "fetch"};
  std::vector<std::string> expected = base;
  for (const char* a : {"--include=/a?b ?1?.obj", "--exclude=", "origin"}) expected.push_back(a);
  expected.insert(expected.end(), {c1, "--"});
  expected.insert(expected.end(), base.begin(), base.end());
  for (const char* a : {"--include=/m.obj", "--exclude=", "origin"}) expected.push_back(a);
  expected.insert(expected.end(), {c2, c1, "--"});  // each commit once, in the order given
  CHECK(fake_calls(fake.dir()) == expected);
}

TEST_CASE("lfs_fetch: the remote is git-lfs's default", "[git]") {
  test::GitRepo repo;
  repo.write("m.obj", kModel);
  std::string c1 = repo.commit("One");
  auto remote_used = [&] {
    test::TempDir fake;
    LfsFetchOptions options;
    options.git = write_fake_git(fake.dir());
    lfs_fetch(open_repository(repo.dir(), GitEnvironment{}), {{c1, "m.obj"}}, options);
    std::vector<std::string> calls = fake_calls(fake.dir());
    return calls.size() >= 3 ? calls[calls.size() - 3] : "";
  };
  CHECK(remote_used() == "origin");  // no remote at all: git-lfs's fallback
  repo.git("remote add upstream https://example.com/a.git");
  CHECK(remote_used() == "upstream");  // the only remote
  repo.git("remote add mirror https://example.com/b.git");
  CHECK(remote_used() == "origin");  // two remotes and nothing chosen
  repo.git("config remote.lfsdefault mirror");
  CHECK(remote_used() == "mirror");
  repo.git("config branch.main.remote upstream");  // the current branch's remote comes first
  CHECK(remote_used() == "upstream");
}

TEST_CASE("lfs_fetch: failures, missing programs and stuck children are reported", "[git]") {
  test::GitRepo repo;
  repo.write("m.obj", kModel);
  std::string c1 = repo.commit("One");
  Repository r = open_repository(repo.dir(), GitEnvironment{});

  test::TempDir failing_dir;
  LfsFetchOptions failing;
  failing.git = write_fake_git(failing_dir.dir(), "exit 2");
  CHECK(lfs_fetch(r, {{c1, "m.obj"}}, failing) == "`git lfs fetch` exited with 2");

  LfsFetchOptions missing;
  missing.git = "/nonexistent/git";
  CHECK(lfs_fetch(r, {{c1, "m.obj"}}, missing) ==
        "`git lfs fetch` could not run or did not finish");

  test::TempDir stuck_dir;
  LfsFetchOptions stuck;
  stuck.git = write_fake_git(stuck_dir.dir(), "exec sleep 30");
  stuck.timeout_ms = 200;
  auto start = std::chrono::steady_clock::now();
  CHECK(lfs_fetch(r, {{c1, "m.obj"}}, stuck) == "`git lfs fetch` could not run or did not finish");
  CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(10));

  // More commits than one call takes are split, so no argument list grows without bound.
  test::TempDir many_dir;
  LfsFetchOptions many;
  many.git = write_fake_git(many_dir.dir());
  std::vector<LfsVersion> versions;
  for (int i = 0; i < 150; ++i)
    versions.push_back({std::string(39, 'a') + char('a' + i % 6) + std::to_string(i), "m.obj"});
  CHECK(lfs_fetch(r, versions, many) == "");
  std::vector<std::string> calls = fake_calls(many_dir.dir());
  CHECK(std::count(calls.begin(), calls.end(), "--") == 2);
}

}  // namespace
}  // namespace meshlog
