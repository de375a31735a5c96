#include "git/lfs.hpp"

#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "support/git_repo.hpp"

namespace meshlog {
namespace {

// A pointer as git-lfs writes it (spec v1): version, oid, size lines.
std::string pointer_text() {
  return "version https://git-lfs.github.com/spec/v1\n"
         "oid sha256:4d7a214614ab2935c943f9e0ff69d22eadbb8f32b1258daaa5e2ca24d17e2393\n"
         "size 12345\n";
}

// A stand-in for git with an lfs subcommand, so smudge is tested without git-lfs installed.
std::string write_fake_git(const std::string& dir, const std::string& smudge_body) {
  std::string path = dir + "/fake-git";
  std::ofstream(path) << "#!/bin/sh\n"
                         "if [ \"$1\" = lfs ] && [ \"$2\" = version ]; then exit 0; fi\n"
                         "if [ \"$1\" = -C ] && [ \"$3\" = lfs ] && [ \"$4\" = smudge ]; then\n"
                         "  cd \"$2\" || exit 3\n"
                      << smudge_body << "\nfi\nexit 1\n";
  chmod(path.c_str(), 0755);
  return path;
}

TEST_CASE("is_lfs_pointer: recognises pointers and nothing else", "[git]") {
  CHECK(is_lfs_pointer(pointer_text()));
  CHECK_FALSE(is_lfs_pointer("v 0 0 0\nf 1 2 3\n"));
  CHECK_FALSE(is_lfs_pointer(""));
  // Only the version line: not a complete pointer.
  CHECK_FALSE(is_lfs_pointer("version https://git-lfs.github.com/spec/v1\n"));
  // A large file that merely starts like a pointer is real content.
  CHECK_FALSE(is_lfs_pointer(pointer_text() + std::string(2000, 'x')));
  CHECK_FALSE(is_lfs_pointer("version https://git-lfs.github.com/spec/v10\noid x\nsize 1\n"));
}

TEST_CASE("lfs_smudge: nothing when git-lfs is missing", "[git]") {
  LfsOptions missing;
  missing.git = "/nonexistent/git";
  CHECK_FALSE(lfs_available(missing));
  CHECK(lfs_smudge("/tmp", pointer_text(), missing) == std::nullopt);
  if (!lfs_available()) {  // this machine's git has no lfs: the real path must say nothing too
    CHECK(lfs_smudge("/tmp", pointer_text()) == std::nullopt);
  }
}

TEST_CASE("lfs_smudge: passes the pointer on stdin in the work tree", "[git]") {
  test::TempDir dir;
  LfsOptions options;
  options.git = write_fake_git(dir.dir(), "  pwd; cat; exit 0");
  CHECK(lfs_available(options));
  CHECK(lfs_smudge(dir.dir(), pointer_text(), options) == dir.dir() + "\n" + pointer_text());
  // A work tree with a space and a quote: arguments reach git untouched, no shell in between.
  std::string odd = dir.dir() + "/it's here";
  std::filesystem::create_directory(odd);
  CHECK(lfs_smudge(odd, pointer_text(), options) == odd + "\n" + pointer_text());
}

TEST_CASE("lfs_smudge: failures, stuck and oversized children give nothing", "[git]") {
  test::TempDir dir;
  LfsOptions failing;
  failing.git = write_fake_git(dir.dir(), "  echo partial; exit 2");
  CHECK(lfs_smudge(dir.dir(), pointer_text(), failing) == std::nullopt);

  test::TempDir stuck_dir;
  LfsOptions stuck;
  stuck.git = write_fake_git(stuck_dir.dir(), "  exec sleep 30");
  stuck.timeout_ms = 200;
  CHECK(lfs_smudge(stuck_dir.dir(), pointer_text(), stuck) == std::nullopt);

  // Closing stdout is not the end: a child that then hangs is still killed at the deadline.
  test::TempDir closed_dir;
  LfsOptions closed;
  closed.git = write_fake_git(closed_dir.dir(), "  exec >&- 0<&-; exec sleep 30");
  closed.timeout_ms = 200;
  CHECK(lfs_smudge(closed_dir.dir(), pointer_text(), closed) == std::nullopt);

  test::TempDir big_dir;
  LfsOptions big;
  big.git = write_fake_git(big_dir.dir(), "  head -c 100000 /dev/zero; exit 0");
  big.max_bytes = 1000;
  CHECK(lfs_smudge(big_dir.dir(), pointer_text(), big) == std::nullopt);

  // A child that never reads its stdin must not kill us with SIGPIPE.
  test::TempDir deaf_dir;
  LfsOptions deaf;
  deaf.git = write_fake_git(deaf_dir.dir(), "  exec 0<&-; echo ok; exit 0");
  CHECK(lfs_smudge(deaf_dir.dir(), std::string(500000, 'p'), deaf) == "ok\n");
}

}  // namespace
}  // namespace meshlog
