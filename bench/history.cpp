// bench-history: `git meshlog <path>` end to end, against the floor of reading every version's
// blob with `git cat-file --batch`.
//
//   bench-history [--scale | --scale-only] [<git-meshlog> [<histories-dir>]]
//
//   --scale           also a history of 10 versions of a ~1.5M-triangle, ~2,000-part OBJ (one
//                     part edited per commit), with peak memory against the newest version alone
//                     (--no-index) and that version's Assimp import alone (issue 9's evidence)
//   --scale-only      that history alone, measured the same way (to iterate on the big model)
//   --bisect          also `git bisect run git meshlog check` on the generated history, for the
//                     first commit that moved a part: with the keyframe cache off, cold and warm
//   <git-meshlog>     the binary to time; default: the git-meshlog next to this program
//   <histories-dir>   folder of *.bundle histories; default: shared/data/histories beside the
//                     checkout (found from this source file's path); skipped when absent
//
// Builds, in a fresh temporary directory removed at exit, a generated 100-commit history of a
// ~200-part OBJ model (fixtures/generate_sequence.hpp), and clones every bundle next to it. Per
// repository it prints the versions of the model, their total blob bytes, the newest version's
// triangles, then wall-clock times (best of 3): git-meshlog --no-pager --color=never --quiet cold
// (its keyframe cache, .git/meshlog, removed before each run) and warm (the cache the cold runs
// filled), git cat-file --batch fed the blob ids collected beforehand, the cold and warm ratios to
// it, warm / cold, and git log --follow for reference. Every child runs with GIT_CONFIG_NOSYSTEM=1
// and HOME inside the temporary directory, so neither system nor user configuration interferes.
#include <fmt/format.h>
#include <malloc.h>
#include <stdlib.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "generate_sequence.hpp"
#include "io/load_mesh.hpp"
#include "io/read_assimp.hpp"
#include "util/run_child.hpp"
#include "write_mesh.hpp"

namespace fs = std::filesystem;

namespace {

// Where a child's stdout goes: captured into a string, or thrown away.
enum class Out { capture, discard };

struct ProcessResult {
  int status = -1;     // exit status; 128 + signal when killed by one
  std::string out;     // stdout when captured
  std::string err;     // the first few KB of stderr
  double wall_ms = 0;  // start to reap
  double cpu_ms = 0;   // the child's user + system time
  long max_rss_kb = 0; // the child's peak resident memory
};

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs argv (argv[0] looked up on PATH, no shell) in `cwd` with run_child. `input_file` empty:
// stdin is /dev/null. `env` entries NAME=VALUE are added to the inherited environment.
ProcessResult run(const std::vector<std::string>& argv, const fs::path& cwd, Out out_mode,
                  const fs::path& input_file = {}, const std::vector<std::string>& env = {}) {
  meshlog::ChildOptions o;
  o.argv = argv;
  o.cwd = cwd;
  o.env = env;
  o.input_file = input_file;
  o.out = out_mode == Out::capture ? meshlog::ChildOutput::capture : meshlog::ChildOutput::discard;
  // stderr is captured too, but only its head is kept: the rest is drained, never blocking.
  o.err = meshlog::ChildOutput::capture;
  // The child is spawned sharing this process's memory until it execs, and Linux starts its peak
  // RSS at this process's peak then (the generated history held several hundred MB): give back
  // what is free and reset the peak to what is resident, so max_rss_kb is the child's own.
  malloc_trim(0);
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  meshlog::ChildResult child = meshlog::run_child(o);
  if (!child.started) throw std::runtime_error("cannot run " + argv[0]);
  ProcessResult r;
  r.status = child.signal ? 128 + child.signal : child.exit_code;
  r.out = std::move(child.out);
  r.err = child.err.substr(0, 4096);
  r.wall_ms = child.wall_ms;
  r.cpu_ms = child.cpu_ms;
  r.max_rss_kb = child.max_rss_kib;
  return r;
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  return lines;
}

// A throwaway directory, removed with everything in it when it goes out of scope.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern =
        std::string(base && *base ? base : "/tmp") + "/meshlog-bench-history-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = fs::canonical(pattern);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct Context {
  fs::path tmp;
  fs::path meshlog;   // the binary under test
};

// Runs git in `repo` and returns its stdout; throws with git's message when it fails.
std::string git(const Context& ctx, const fs::path& repo, const std::vector<std::string>& args,
                const std::vector<std::string>& env = {}) {
  std::vector<std::string> argv = {"git"};
  argv.insert(argv.end(), args.begin(), args.end());
  ProcessResult r = run(argv, repo, Out::capture, {}, env);
  if (r.status != 0) {
    std::string what;
    for (const std::string& a : args) what += " " + a;
    throw std::runtime_error(
        fmt::format("git{} failed ({}): {}", what, r.status, first_line(r.err)));
  }
  return r.out;
}

struct Repo {
  std::string name;
  fs::path dir;
  std::string file;                 // the model, relative to dir
  std::optional<size_t> triangles;  // newest version, when it loads
};

// A generated history: one commit per frame, identical frames committed as empty commits.
Repo make_generated(const Context& ctx, const meshlog::GenerateOptions& options,
                    const std::string& name) {
  meshlog::GeneratedSequence sequence = meshlog::generate_sequence(options);
  Repo repo{name, ctx.tmp / name, "model.obj", std::nullopt};
  fs::create_directories(repo.dir);
  git(ctx, repo.dir, {"init", "-q", "-b", "main"});
  const long long epoch = 1700000000;  // fixed dates, an hour apart, so the history is repeatable
  for (size_t f = 0; f < sequence.frames.size(); ++f) {
    std::ofstream(repo.dir / repo.file, std::ios::binary)
        << meshlog::write_mesh(sequence.frames[f], "obj");
    git(ctx, repo.dir, {"add", "--", repo.file});
    std::string date = fmt::format("@{} +0000", epoch + 3600 * (long long)f);
    git(ctx, repo.dir,
        {"commit", "-q", "--allow-empty", "--no-verify", "-m", fmt::format("frame {:03}", f)},
        {"GIT_AUTHOR_DATE=" + date, "GIT_COMMITTER_DATE=" + date});
  }
  repo.triangles = sequence.frames.back().triangles.size();
  return repo;
}

std::optional<Repo> clone_bundle(const Context& ctx, const fs::path& bundle) {
  Repo repo{bundle.stem().string(), ctx.tmp / "clones" / bundle.stem(), "", std::nullopt};
  fs::create_directories(repo.dir.parent_path());
  git(ctx, ctx.tmp, {"clone", "-q", bundle.string(), repo.dir.string()});
  std::vector<std::string> files = split_lines(git(ctx, repo.dir, {"ls-files"}));
  if (files.size() != 1) {
    fmt::print("{}: skipped, git ls-files lists {} files, expected one\n", repo.name, files.size());
    return std::nullopt;
  }
  repo.file = files[0];
  meshlog::LoadResult loaded = meshlog::load_mesh(read_file(repo.dir / repo.file), repo.file);
  if (loaded.ok()) repo.triangles = loaded.mesh.triangles.size();
  return repo;
}

struct Timing {
  double best_ms = 0;
  double best_cpu_ms = 0;
  long max_rss_kb = 0;  // the largest of the runs
  int status = 0;
  std::string err;
};

// Best wall time of `runs` runs (fewer when one run alone takes very long); the first failure
// stops the repetition and is reported.
// `before_each`, when given, runs untimed before every run.
Timing best_of(int runs, const std::vector<std::string>& argv, const fs::path& cwd,
               const Context& ctx, const fs::path& input = {},
               const std::function<void()>& before_each = {}) {
  Timing t;
  double spent = 0;
  for (int i = 0; i < runs; ++i) {
    if (before_each) before_each();
    ProcessResult r = run(argv, cwd, Out::discard, input);
    if (i == 0 || r.wall_ms < t.best_ms) t.best_ms = r.wall_ms;
    if (i == 0 || r.cpu_ms < t.best_cpu_ms) t.best_cpu_ms = r.cpu_ms;
    t.max_rss_kb = std::max(t.max_rss_kb, r.max_rss_kb);
    spent += r.wall_ms;
    if (r.status != 0) {
      t.status = r.status;
      t.err = first_line(r.err);
      break;
    }
    if (spent > 40000) break;  // keep the whole benchmark within a few minutes
  }
  return t;
}

void print_header() {
  fmt::print("{:<22} {:>8} {:>8} {:>9} {:>8} {:>9} {:>8} {:>8} {:>6} {:>6} {:>9} {:>7}\n",
             "repository", "versions", "blob MB", "triangles", "cold ms", "(cpu ms)", "warm ms",
             "cat ms", "cold", "warm", "warm/cold", "log ms");
  fmt::print("{:-<22} {:->8} {:->8} {:->9} {:->8} {:->9} {:->8} {:->8} {:->6} {:->6} {:->9} {:->7}\n",
             "", "", "", "", "", "", "", "", "", "", "", "");
}

// The scale history's newest version on its own: --no-index and Assimp's import of the same
// bytes, in this process, against the history's peak memory. This process links the library, so
// Assimp's big blocks are on 2 MB pages here as git-meshlog's are (util/huge_pages.hpp).
void bench_alone(const Context& ctx, const Repo& repo, const Timing& history) {
  const fs::path file = repo.dir / repo.file;
  Timing alone = best_of(3, {ctx.meshlog.string(), "--no-index", "--format=json", "--quiet",
                             file.string()},
                         repo.dir, ctx);
  const std::string bytes = read_file(file);
  double assimp_ms = 0, assimp_cpu_ms = 0;
  for (int i = 0; i < 3; ++i) {
    auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();  // this process's CPU time; Assimp runs here
    meshlog::LoadResult r = meshlog::read_assimp(bytes, "obj");
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
    double cpu_ms = 1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    if (!r.ok()) throw std::runtime_error("assimp: " + r.error);
    assimp_ms = i == 0 ? ms : std::min(assimp_ms, ms);
    assimp_cpu_ms = i == 0 ? cpu_ms : std::min(assimp_cpu_ms, cpu_ms);
  }
  // On a loaded machine wall time is mostly waiting; CPU time says what each costs.
  fmt::print("\n{}: newest version alone ({:.1f} MB): --no-index --format=json {:.1f} ms "
             "(cpu {:.1f} ms), peak RSS {:.0f} MB; Assimp's import alone {:.1f} ms (cpu {:.1f} "
             "ms): {:.1f}x wall, {:.1f}x cpu\n",
             repo.name, bytes.size() / (1024.0 * 1024.0), alone.best_ms, alone.best_cpu_ms,
             alone.max_rss_kb / 1024.0, assimp_ms, assimp_cpu_ms,
             assimp_ms / std::max(alone.best_ms, 1e-3),
             assimp_cpu_ms / std::max(alone.best_cpu_ms, 1e-3));
  fmt::print("{}: history cold peak RSS {:.0f} MB = {:.2f}x the version alone\n", repo.name,
             history.max_rss_kb / 1024.0, double(history.max_rss_kb) / std::max(alone.max_rss_kb, 1L));
}

Timing bench(const Context& ctx, const Repo& repo) {
  // Blob ids of every version, along renames as git-meshlog follows them: with --raw each commit
  // lists ":<old mode> <new mode> <old id> <new id> <status>\t<path>"; a deletion's new id is 0.
  std::vector<std::string> blobs;
  std::string log =
      git(ctx, repo.dir, {"log", "--follow", "--format=", "--raw", "--no-abbrev", "--", repo.file});
  for (const std::string& line : split_lines(log)) {
    if (line.empty() || line[0] != ':') continue;
    std::istringstream fields(line.substr(1));
    std::string old_mode, new_mode, old_id, new_id;
    fields >> old_mode >> new_mode >> old_id >> new_id;
    if (new_id.find_first_not_of('0') != std::string::npos) blobs.push_back(new_id);
  }
  fs::path ids = ctx.tmp / (repo.name + ".blob-ids");
  {
    std::ofstream out(ids);
    for (const std::string& id : blobs) out << id << '\n';
  }
  // Sizes from --batch-check, untimed.
  size_t bytes = 0;
  ProcessResult sizes =
      run({"git", "cat-file", "--batch-check=%(objectsize)"}, repo.dir, Out::capture, ids);
  for (const std::string& line : split_lines(sizes.out)) bytes += std::stoull(line);

  const std::vector<std::string> meshlog_argv = {ctx.meshlog.string(), "--no-pager",
                                                 "--color=never", "--quiet", repo.file};
  const fs::path cache = repo.dir / ".git" / "meshlog";
  Timing meshlog = best_of(3, meshlog_argv, repo.dir, ctx, {}, [&] { fs::remove_all(cache); });
  Timing warm = best_of(3, meshlog_argv, repo.dir, ctx);
  Timing cat = best_of(3, {"git", "cat-file", "--batch"}, repo.dir, ctx, ids);
  Timing log_time =
      best_of(3, {"git", "log", "--follow", "--format=%h", "--", repo.file}, repo.dir, ctx);

  std::string triangles = repo.triangles ? std::to_string(*repo.triangles) : "-";
  const double floor_ms = std::max(cat.best_ms, 1e-3);
  fmt::print(
      "{:<22} {:>8} {:>8.2f} {:>9} {:>8.1f} {:>9.1f} {:>8.1f} {:>8.1f} {:>5.1f}x {:>5.1f}x {:>9.2f} "
      "{:>7.1f}\n",
      repo.name, blobs.size(), bytes / (1024.0 * 1024.0), triangles, meshlog.best_ms,
      meshlog.best_cpu_ms, warm.best_ms, cat.best_ms, meshlog.best_ms / floor_ms,
      warm.best_ms / floor_ms, warm.best_ms / std::max(meshlog.best_ms, 1e-3), log_time.best_ms);
  for (const Timing* t : {&meshlog, &warm})
    if (t->status != 0) fmt::print("  ! git-meshlog exited {}: {}\n", t->status, t->err);
  if (cat.status != 0) fmt::print("  ! git cat-file exited {}: {}\n", cat.status, cat.err);
  if (log_time.status != 0)
    fmt::print("  ! git log exited {}: {}\n", log_time.status, log_time.err);
  std::fflush(stdout);
  return meshlog;
}

// The first commit of the generated history that edits a part which was there from the start:
// `git bisect run git meshlog check` must find it. Timed with the cache off (meshlog.cache=false
// reaches every check through GIT_CONFIG_PARAMETERS), cold (cache removed) and warm.
void bench_bisect(const Context& ctx, const Repo& repo, const meshlog::GenerateOptions& options) {
  const meshlog::GeneratedSequence sequence = meshlog::generate_sequence(options);
  const size_t frames = sequence.frames.size();
  std::vector<uint32_t> first_edit(sequence.part_names.size(), UINT32_MAX);
  for (const meshlog::TruthEvent& e : sequence.truth)
    if (e.part < first_edit.size()) first_edit[e.part] = std::min(first_edit[e.part], e.frame);
  // A part of frame 0 with a unique name, first edited nearest the middle of the history.
  std::map<std::string, int> names;
  for (const meshlog::FramePart& p : sequence.parts[0]) ++names[sequence.part_names[p.part]];
  int64_t part = -1;
  for (const meshlog::FramePart& p : sequence.parts[0]) {
    const uint32_t f = first_edit[p.part];
    if (f == UINT32_MAX || names[sequence.part_names[p.part]] != 1) continue;
    if (part < 0 || std::abs(int64_t(f) - int64_t(frames / 2)) <
                        std::abs(int64_t(first_edit[part]) - int64_t(frames / 2)))
      part = p.part;
  }
  if (part < 0) {
    fmt::print("\nbisect: skipped, no part of frame 0 is edited later\n");
    return;
  }
  const std::string name = sequence.part_names[size_t(part)];
  const std::vector<std::string> commits =
      split_lines(git(ctx, repo.dir, {"rev-list", "--reverse", "HEAD"}));
  const std::string expected = commits.at(first_edit[size_t(part)]);
  auto run_bisect = [&](bool cache_on) {
    git(ctx, repo.dir, {"bisect", "start", commits.back(), commits.front()});
    std::vector<std::string> argv = {"git"};
    if (!cache_on) argv.insert(argv.end(), {"-c", "meshlog.cache=false"});
    argv.insert(argv.end(), {"bisect", "run", ctx.meshlog.string(), "check", "-q", repo.file,
                             "--part", name});
    ProcessResult r = run(argv, repo.dir, Out::capture);
    git(ctx, repo.dir, {"bisect", "reset"});
    const bool found = r.out.find(expected + " is the first bad commit") != std::string::npos;
    return std::make_pair(r.wall_ms, found);
  };
  const fs::path cache = repo.dir / ".git" / "meshlog";
  fs::remove_all(cache);
  auto [off_ms, off_found] = run_bisect(false);
  fs::remove_all(cache);
  auto [cold_ms, cold_found] = run_bisect(true);
  auto [warm_ms, warm_found] = run_bisect(true);
  fmt::print("\nbisect over {} commits for the first edit of \"{}\" (frame {}): cache off "
             "{:.0f} ms, cold {:.0f} ms, warm {:.0f} ms ({:.2f}x of off); found it: {}\n",
             commits.size(), name, first_edit[size_t(part)], off_ms, cold_ms, warm_ms,
             warm_ms / std::max(off_ms, 1e-3),
             off_found && cold_found && warm_found ? "yes" : "NO");
}

}  // namespace

int main(int argc, char** argv) {
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    const bool scale_only = std::erase(args, "--scale-only") > 0;
    const bool scale = std::erase(args, "--scale") > 0 || scale_only;
    const bool bisect = std::erase(args, "--bisect") > 0;
    fs::path meshlog = args.size() > 0 ? fs::path(args[0])
                                : fs::canonical("/proc/self/exe").parent_path() / "git-meshlog";
    if (!fs::exists(meshlog)) throw std::runtime_error("no git-meshlog at " + meshlog.string());
    meshlog = fs::absolute(meshlog);  // the children run in other directories
    fs::path histories = args.size() > 1 ? fs::path(args[1])
                                  : fs::path(__FILE__).parent_path().parent_path().parent_path() /
                                        "shared/data/histories";

    TempDir tmp;
    Context ctx{tmp.path(), meshlog};
    fs::create_directories(ctx.tmp / "home");
    // Every child inherits this: no system or user git configuration, fixed identities, no pager.
    setenv("GIT_CONFIG_NOSYSTEM", "1", 1);
    setenv("HOME", (ctx.tmp / "home").c_str(), 1);
    setenv("XDG_CONFIG_HOME", (ctx.tmp / "home" / ".config").c_str(), 1);
    unsetenv("GIT_CONFIG_GLOBAL");
    for (const char* name : {"GIT_DIR", "GIT_WORK_TREE", "GIT_INDEX_FILE", "GIT_OBJECT_DIRECTORY",
                             "GIT_CEILING_DIRECTORIES", "GIT_CONFIG", "GIT_CONFIG_PARAMETERS"})
      unsetenv(name);
    setenv("GIT_AUTHOR_NAME", "Bench Author", 1);
    setenv("GIT_AUTHOR_EMAIL", "author@example.com", 1);
    setenv("GIT_COMMITTER_NAME", "Bench Committer", 1);
    setenv("GIT_COMMITTER_EMAIL", "committer@example.com", 1);
    setenv("GIT_PAGER", "cat", 1);
    setenv("GIT_TERMINAL_PROMPT", "0", 1);

    // Relative to the working directory, so pasted output names no path of this machine.
    fmt::print("git-meshlog: {}\n", std::filesystem::relative(meshlog).string());
    fmt::print("{}", git(ctx, ctx.tmp, {"--version"}));
    std::vector<Repo> repos;
    meshlog::GenerateOptions generated;
    generated.seed = 7;
    generated.parts = 200;
    generated.frames = 100;
    if (!scale_only) {
      auto start = std::chrono::steady_clock::now();
      repos.push_back(make_generated(ctx, generated, "generated-200x100"));
      double setup_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      fmt::print("generated history: 100 commits in {:.1f} s\n", setup_s);
    }
    std::error_code ec;
    if (!scale_only && fs::is_directory(histories, ec)) {
      std::vector<fs::path> bundles;
      for (const auto& entry : fs::directory_iterator(histories)) {
        if (entry.path().extension() == ".bundle") bundles.push_back(entry.path());
      }
      std::sort(bundles.begin(), bundles.end());
      for (const fs::path& bundle : bundles) {
        if (std::optional<Repo> repo = clone_bundle(ctx, bundle)) repos.push_back(*repo);
      }
    }
    if (scale) {
      meshlog::GenerateOptions big;
      big.seed = 11;
      big.parts = 2000;
      big.frames = 10;
      big.polygons_per_part = 750;
      big.min_edits = big.max_edits = 1;
      big.still_probability = 0;
      repos.push_back(make_generated(ctx, big, "generated-2000x10"));
    }
    // The machine may be shared: the load it ran under goes with the numbers.
    const auto load = [] { return first_line(read_file("/proc/loadavg")); };
    fmt::print("load average at start: {}\n", load());
    fmt::print("wall-clock ms, best of 3; cold, warm = git-meshlog / cat-file\n\n");
    print_header();
    for (const Repo& repo : repos) {
      Timing history = bench(ctx, repo);
      if (repo.name == "generated-2000x10") bench_alone(ctx, repo, history);
    }
    if (bisect && !scale_only) bench_bisect(ctx, repos.front(), generated);
    fmt::print("\nload average at the end: {}\n", load());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fatal: %s\n", e.what());
    return 128;
  }
  return 0;
}
