// disk_keyframe: a model file on disk as `git meshlog summary` reads it — split into parts, or
// an error that tells the bytes apart, or the status of bytes that are not there.
#include <catch2/catch.hpp>
#include <string>

#include "history/disk_keyframe.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/table_model.hpp"
#include "util/errors.hpp"

using namespace meshlog;
using namespace meshlog::test;

TEST_CASE("disk_keyframe: a model is split into its parts, by the reader its name picks",
          "[history]") {
  TempDir dir;
  const DiskKeyframe table = disk_keyframe(write_file(dir, "table.obj", table_obj()), {});
  REQUIRE(table.status.ok());
  CHECK(table.error.empty());
  CHECK(table.format == "obj");
  CHECK(table.keyframe.components.size() == 5);  // the top and four legs
}

TEST_CASE("disk_keyframe: bytes no reader takes are named by size and blob id", "[history]") {
  TempDir dir;
  // A facet with no vertices: not an ASCII STL, and too short for a binary one.
  const std::string bytes = "solid x\nfacet garbage\n";
  const DiskKeyframe bad = disk_keyframe(write_file(dir, "bad.stl", bytes), {});
  REQUIRE(bad.status.ok());
  CHECK(!bad.error.empty());
  CHECK(bad.size == bytes.size());
  CHECK(bad.blob_id == run_command("printf %s " + shell_quote(bytes) + " | git hash-object --stdin")
                           .output.substr(0, 40));
  CHECK(bad.keyframe.components.empty());
}

TEST_CASE("disk_keyframe: a missing file is fatal, an LFS pointer without its object a status",
          "[history]") {
  TempDir dir;
  CHECK_THROWS_AS(disk_keyframe(dir.dir() + "/nosuch.stl", {}), FatalError);
  const std::string pointer =
      "version https://git-lfs.github.com/spec/v1\noid sha256:" + std::string(64, '0') +
      "\nsize 12\n";
  const DiskKeyframe lfs = disk_keyframe(write_file(dir, "pointer.stl", pointer), {});
  CHECK(lfs.status.kind == FrameStatus::Kind::lfs_pointer);
  CHECK(lfs.error.empty());
}
