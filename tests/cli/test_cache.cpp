// The keyframe cache end to end (cache/keyframe_cache.hpp): a warm run prints exactly what a cold
// run and --no-cache print, it writes nothing but <git dir>/meshlog/cache/, and it is off,
// read-only or bounded as the user says. git_meshlog() checks after every run that nothing
// outside the cache changed.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "generate_sequence.hpp"
#include "support/git_repo.hpp"
#include "support/meshlog_runner.hpp"
#include "support/run_process.hpp"
#include "write_mesh.hpp"

using namespace meshlog;
using namespace meshlog::test;
namespace fs = std::filesystem;

namespace {

// A history of model.obj, one commit per frame of a generated sequence with turns, moves,
// dents and stretches: steps whose comparisons the cache must give back exactly.
void commit_sequence(GitRepo& repo, uint64_t seed) {
  GenerateOptions options;
  options.seed = seed;
  options.base = BaseModel::furniture;
  options.parts = 40;
  options.frames = 5;
  options.edits = {Edit::turn, Edit::move, Edit::dent, Edit::stretch, Edit::add, Edit::remove};
  options.still_probability = 0;
  const GeneratedSequence seq = generate_sequence(options);
  for (size_t i = 0; i < seq.frames.size(); ++i) {
    repo.write("model.obj", write_mesh(seq.frames[i], "obj"));
    repo.commit("frame " + std::to_string(i));
  }
}

std::string cache_dir(const GitRepo& repo) { return repo.dir() + "/.git/meshlog/cache"; }

std::vector<fs::path> cache_files(const GitRepo& repo) {
  std::vector<fs::path> files;
  if (!fs::exists(cache_dir(repo))) return files;
  for (const auto& entry : fs::recursive_directory_iterator(cache_dir(repo)))
    if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

uint64_t cache_bytes(const GitRepo& repo) {
  uint64_t total = 0;
  for (const fs::path& file : cache_files(repo)) total += fs::file_size(file);
  return total;
}

// `git [-c <config>] meshlog [<options>] --format=json model.obj`.
std::string json_log(const GitRepo& repo, std::vector<std::string> options = {},
                     const std::string& config = "") {
  std::vector<std::string> args;
  if (!config.empty()) args = {"-c", config};
  args.push_back("meshlog");
  args.insert(args.end(), options.begin(), options.end());
  args.push_back("--format=json");
  args.push_back("model.obj");
  ProcessResult r = git_unchanged(repo.dir(), args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  return r.out;
}

}  // namespace

TEST_CASE("cache: a warm run prints what a cold one and --no-cache print", "[cli][cache]") {
  GitRepo repo;
  commit_sequence(repo, 10);
  const std::string uncached = json_log(repo, {"--no-cache"});
  CHECK(cache_files(repo).empty());
  // The steps have registrations to keep.
  CHECK(contains(uncached, "\"op\": \"rotated\""));
  CHECK(contains(uncached, "\"op\": \"translated\""));
  CHECK(contains(uncached, "\"op\": \"reshaped\""));

  const std::string cold = json_log(repo);
  const std::vector<fs::path> stored = cache_files(repo);
  // A keyframe and the comparisons into it, per version.
  CHECK(stored.size() >= 5);
  const std::string warm = json_log(repo);
  CHECK(cold == uncached);
  CHECK(warm == uncached);
  CHECK(cache_files(repo).size() == stored.size());  // nothing new to store

  // The text views and blame read the same cache.
  ProcessResult text = git_meshlog(repo.dir(), {"--color=never", "model.obj"});
  ProcessResult text_uncached = git_meshlog(repo.dir(), {"--color=never", "--no-cache", "model.obj"});
  CHECK(text.out == text_uncached.out);
  ProcessResult blame = git_meshlog(repo.dir(), {"blame", "--format=json", "model.obj"});
  ProcessResult blame_uncached =
      git_meshlog(repo.dir(), {"blame", "--no-cache", "--format=json", "model.obj"});
  REQUIRE(blame.exit_code == 0);
  CHECK(blame.out == blame_uncached.out);
}

TEST_CASE("cache: corrupt or truncated entries are misses, never a different log", "[cli][cache]") {
  GitRepo repo;
  commit_sequence(repo, 9);
  const std::string uncached = json_log(repo, {"--no-cache"});
  json_log(repo);
  std::vector<fs::path> files = cache_files(repo);
  REQUIRE(!files.empty());
  SECTION("a byte flipped in the middle of every entry") {
    for (const fs::path& file : files) {
      std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
      f.seekp(std::streamoff(fs::file_size(file) / 2));
      f.put('\x5a' ^ char(file.string().size()));
    }
  }
  SECTION("every entry cut to half its length") {
    for (const fs::path& file : files) fs::resize_file(file, fs::file_size(file) / 2);
  }
  SECTION("every entry replaced by another's bytes") {
    const fs::path first = files.front();
    for (const fs::path& file : files)
      if (file != first) fs::copy_file(first, file, fs::copy_options::overwrite_existing);
  }
  CHECK(json_log(repo) == uncached);
  CHECK(json_log(repo) == uncached);  // and the entries made again are good ones
}

TEST_CASE("cache: off by config, and only read where the repository is not ours", "[cli][cache]") {
  GitRepo repo;
  commit_sequence(repo, 11);
  const std::string uncached = json_log(repo, {"--no-cache"});

  CHECK(json_log(repo, {}, "meshlog.cache=false") == uncached);
  CHECK(cache_files(repo).empty());
  ProcessResult bad =
      git_unchanged(repo.dir(), {"-c", "meshlog.cache=maybe", "meshlog", "model.obj"});
  CHECK(bad.exit_code == 128);
  CHECK(contains(bad.err, "bad config value 'maybe' for 'meshlog.cache'"));
  // --cache wins over the config, as --lfs-fetch does.
  CHECK(json_log(repo, {"--cache"}, "meshlog.cache=false") == uncached);
  CHECK(!cache_files(repo).empty());
  fs::remove_all(repo.dir() + "/.git/meshlog");

  // Another user's repository, trusted by safe.directory (root can tell only by the owner; others
  // also by the permissions).
  TempDir home;
  write_file(home, ".gitconfig", "[safe]\n\tdirectory = " + repo.dir() + "\n");
  const std::vector<std::string> trusted = {"HOME=" + home.dir(),
                                            "GIT_CONFIG_GLOBAL=" + home.dir() + "/.gitconfig"};
  const std::string git_dir = repo.dir() + "/.git";
  const bool root = ::geteuid() == 0;
  if (root)
    REQUIRE(::chown(git_dir.c_str(), 4242, 4242) == 0);
  else
    fs::permissions(git_dir, fs::perms::owner_write, fs::perm_options::remove);
  ProcessResult r =
      git_unchanged(repo.dir(), {"meshlog", "--format=json", "model.obj"}, trusted);
  if (root)
    REQUIRE(::chown(git_dir.c_str(), 0, 0) == 0);
  else
    fs::permissions(git_dir, fs::perms::owner_write, fs::perm_options::add);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(r.out == uncached);
  CHECK(!fs::exists(repo.dir() + "/.git/meshlog"));
}

TEST_CASE("cache: meshlog.cacheSize bounds it, the least recently used entries go", "[cli][cache]") {
  GitRepo repo;
  commit_sequence(repo, 8);
  json_log(repo);
  const uint64_t full = cache_bytes(repo);
  REQUIRE(full > 0);
  fs::remove_all(repo.dir() + "/.git/meshlog");

  const uint64_t bound = full / 2;
  const std::string size = "meshlog.cacheSize=" + std::to_string(bound);
  const std::string uncached = json_log(repo, {"--no-cache"});
  CHECK(json_log(repo, {}, size) == uncached);
  const uint64_t kept = cache_bytes(repo);
  CHECK(kept > 0);
  CHECK(kept <= bound);

  ProcessResult bad =
      git_unchanged(repo.dir(), {"-c", "meshlog.cacheSize=lots", "meshlog", "model.obj"});
  CHECK(bad.exit_code == 128);
  CHECK(contains(bad.err, "bad config value 'lots' for 'meshlog.cacheSize'"));
}

namespace {

// `git meshlog cache <args>`, which may write (notes, the cache): no unchanged-tree check.
ProcessResult cache_command(const GitRepo& repo, std::vector<std::string> args) {
  args.insert(args.begin(), {"git", "meshlog", "cache"});
  return run_process(args, repo.dir(), git_env(repo.dir()));
}

size_t count_after(const std::string& text, const std::string& before_number) {
  const size_t at = text.find(before_number);
  return at == std::string::npos ? SIZE_MAX : std::stoul(text.substr(at + before_number.size()));
}

}  // namespace

TEST_CASE("cache: --export writes only notes, --import makes a clone warm", "[cli][cache]") {
  GitRepo origin;
  commit_sequence(origin, 10);
  const std::string uncached = json_log(origin, {"--no-cache"});
  const std::string refs = origin.git("for-each-ref");
  const std::string index = origin.git("ls-files --stage");
  const auto tree = hash_tree(origin.dir() + "/.git/refs/heads");

  ProcessResult exported = cache_command(origin, {"--export", "model.obj"});
  INFO(exported.err);
  REQUIRE(exported.exit_code == 0);
  CHECK(split_lines(origin.git("notes --ref meshlog list")).size() == 5);  // one per version
  std::string refs_after;
  for (const std::string& line : split_lines(origin.git("for-each-ref")))
    if (!contains(line, "refs/notes/meshlog")) refs_after += line + "\n";
  CHECK(refs_after == refs);
  CHECK(origin.git("ls-files --stage") == index);
  CHECK(origin.git("status --porcelain").empty());
  CHECK(hash_tree(origin.dir() + "/.git/refs/heads") == tree);
  const size_t entries = cache_files(origin).size();
  CHECK(count_after(exported.err, "exported ") == entries);
  // Again: the notes hold it all already, no new commit.
  const std::string notes_commit = origin.git("rev-parse refs/notes/meshlog");
  REQUIRE(cache_command(origin, {"--export", "model.obj"}).exit_code == 0);
  CHECK(origin.git("rev-parse refs/notes/meshlog") == notes_commit);

  GitRepo clone(origin.dir());
  clone.git("fetch -q origin refs/notes/meshlog:refs/notes/meshlog");
  ProcessResult imported = cache_command(clone, {"--import"});
  INFO(imported.err);
  REQUIRE(imported.exit_code == 0);
  CHECK(count_after(imported.err, "imported ") == entries);
  CHECK(cache_files(clone).size() == entries);
  // Warm from the first run: the same log, and nothing left to compute and store.
  CHECK(json_log(clone) == uncached);
  CHECK(cache_files(clone).size() == entries);

  SECTION("notes that lie are left out") {
    fs::remove_all(clone.dir() + "/.git/meshlog");
    const std::vector<std::string> annotated = split_lines(clone.git("notes --ref meshlog list"));
    REQUIRE(annotated.size() == 5);
    auto field = [](const std::string& line, int n) {
      return n == 0 ? line.substr(0, line.find(' ')) : line.substr(line.find(' ') + 1);
    };
    // One version's note put on another blob, and garbage on a third.
    clone.git("notes --ref meshlog add -f -C " + field(annotated[0], 0) + " " +
              field(annotated[1], 1));
    clone.git("notes --ref meshlog add -f -m garbage " + field(annotated[2], 1));
    ProcessResult r = cache_command(clone, {"--import"});
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(count_after(r.err, "other builds or settings left out, ") >= 2);
    CHECK(json_log(clone) == uncached);
  }
}

TEST_CASE("cache: bad usage is a usage error", "[cli][cache]") {
  GitRepo repo;
  commit_sequence(repo, 8);
  CHECK(cache_command(repo, {}).exit_code == 129);
  CHECK(cache_command(repo, {"--export"}).exit_code == 129);
  CHECK(cache_command(repo, {"--export", "--import", "model.obj"}).exit_code == 129);
  CHECK(cache_command(repo, {"--import", "model.obj"}).exit_code == 129);
  ProcessResult off = run_process({"git", "-c", "meshlog.cache=false", "meshlog", "cache", "--import"},
                                  repo.dir(), git_env(repo.dir()));
  CHECK(off.exit_code == 128);
  CHECK(contains(off.err, "the keyframe cache is off"));
  CHECK(!fs::exists(repo.dir() + "/.git/refs/notes/meshlog"));
}
