#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>

#include "history/load_frames.hpp"
#include "history/read_disk_file.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/table_model.hpp"

using namespace meshlog;

TEST_CASE("load_frames: versions with the same blob are read and segmented once", "[history]") {
  // A revert brings back an earlier blob: frames 0 and 2 share key "a".
  std::atomic<int> reads_a{0}, reads_b{0};
  auto source = [](std::string name, std::string key, std::atomic<int>& reads, std::string bytes) {
    FrameSource s;
    s.name = name;
    s.file_name = "m.obj";
    s.key = key;
    s.read = [&reads, bytes] {
      ++reads;
      return bytes;
    };
    return s;
  };
  std::vector<FrameSource> sources = {
      source("v1", "a", reads_a, test::table_obj()),
      source("v2", "b", reads_b, test::table_obj({.lamp = true})),
      source("v3", "a", reads_a, test::table_obj()),
  };
  Report report;
  load_frames(sources, {}, report);
  CHECK(reads_a == 1);
  CHECK(reads_b == 1);
  REQUIRE(report.frames.size() == 3);
  CHECK(report.frames[2].name == "v3");
  CHECK(report.frames[2].components == 5);
  REQUIRE(report.keyframes.size() == 3);
  CHECK(report.keyframes[2].components.size() == report.keyframes[0].components.size());
}

TEST_CASE("load_frames: a bad version is marked and the others load", "[history]") {
  std::vector<FrameSource> sources(3);
  for (size_t i = 0; i < 3; ++i) {
    sources[i].name = "v" + std::to_string(i);
    sources[i].file_name = "m.obj";
  }
  sources[0].read = [] { return test::table_obj(); };
  sources[1].read = [] { return std::string("f 1 2 3\n"); };  // indices with no vertices
  sources[2].status = {FrameStatus::Kind::deleted, "the commit removed the file"};
  Report report;
  load_frames(sources, {}, report);
  CHECK(report.frames[0].status.ok());
  CHECK(report.frames[1].status.kind == FrameStatus::Kind::unreadable);
  CHECK(report.frames[1].status.reason.find("obj") != std::string::npos);
  CHECK(report.frames[2].status.deleted());
  CHECK(report.frames[2].status.reason == "the commit removed the file");
  CHECK(report.analysed == std::vector<uint32_t>{0});
}

TEST_CASE("load_frames: a status the reader returns is the frame's, with its reason", "[history]") {
  // An LFS pointer without its object: the read says so instead of giving bytes, and the
  // version is neither loaded nor shared with another one of the same key.
  std::vector<FrameSource> sources(2);
  for (size_t i = 0; i < 2; ++i) {
    sources[i].name = "v" + std::to_string(i);
    sources[i].file_name = "m.obj";
    sources[i].key = "same blob";
  }
  sources[0].read = [] {
    return FrameStatus{FrameStatus::Kind::lfs_pointer, "a Git LFS pointer (object 1234…)"};
  };
  Report report;
  load_frames(sources, {}, report);
  REQUIRE(report.frames.size() == 2);
  for (const FrameInfo& f : report.frames) {
    CHECK(f.status.kind == FrameStatus::Kind::lfs_pointer);
    CHECK(f.status.reason == "a Git LFS pointer (object 1234…)");
    CHECK(f.status.unreadable());
  }
  CHECK(report.analysed.empty());
}

TEST_CASE("FrameStatus: each kind keeps the spelling the JSON and text always had", "[history]") {
  using K = FrameStatus::Kind;
  CHECK(to_string(K::ok) == "ok");
  CHECK(to_string(K::unreadable) == "unreadable");
  CHECK(to_string(K::lfs_pointer) == "lfs-pointer");
  CHECK(to_string(K::missing) == "missing");
  CHECK(to_string(K::symlink) == "symlink");
  CHECK(to_string(K::deleted) == "deleted");
}

TEST_CASE("load_frames: a file that shrinks while it is read is a frame error", "[history]") {
  // Big enough to be mapped (read_disk_file), cut short after it is read and before it is
  // parsed: what survives still parses (the model, then zeros where comments were).
  test::TempDir tmp;
  std::string bytes = test::table_obj();
  const size_t model = bytes.size();
  while (bytes.size() < (size_t{5} << 20)) bytes += "# padding, as an exporter's header may be\n";
  const std::string path = test::write_file(tmp, "m.obj", bytes);
  std::vector<FrameSource> sources(2);
  for (size_t i = 0; i < 2; ++i) {
    sources[i].name = "v" + std::to_string(i);
    sources[i].file_name = "m.obj";
  }
  sources[0].read = [] { return test::table_obj(); };
  const ReadLimits limits;
  sources[1].read = [&] {
    FrameBytes read = read_disk_file(path, limits);
    REQUIRE(::truncate(path.c_str(), off_t(model + 4096)) == 0);
    return read;
  };
  Report report;
  load_frames(sources, {}, report);
  CHECK(report.frames[0].status.ok());
  CHECK(report.frames[1].status.kind == FrameStatus::Kind::unreadable);
  CHECK(report.frames[1].status.reason.find("changed while it was read") != std::string::npos);
}
