// bench-fuzz_assimp: a mutation run of the Assimp path through the guard, against the real binary.
// Not a test: thousands of child processes take minutes.
//
//   bench-fuzz_assimp [--mutants N] [--seed S] [--jobs J] [--keep DIR] [--binary PATH]
//
// For each seed — COLLADA, glTF (buffer inline as a data URI), GLB, ASCII FBX and 3MF (a stored
// zip of the OPC parts) — N mutants (default 800) are written to a temporary folder and read with
// `git-meshlog summary <file>`, J at a time (default 2). Mutations, chosen at random per mutant:
// flipped bits, bytes set to "interesting" values (0, 0xff, quotes, '<', control bytes), spans
// deleted or repeated, a number token replaced by one that broke Assimp before ("e", "-1",
// "4294967296", "1e308", ...), a 32-bit word set to a huge length (GLB chunk headers), the file cut
// short; for 3MF the model XML is mutated and zipped again (valid CRCs) as often as the raw zip.
//
// Prints per format: mutants, read ok, unreadable (the guard's status or the reader's error; of
// those, "caught": the importer crashed in the guarded child, "limit": it ran out of memory or
// time there), other exits, crashes of git-meshlog itself (a signal), runs past the time limit, and
// the slowest run with the largest peak resident memory that wait4 reports for the run (git-meshlog
// and the guarded child it waited for; the child's address space is bounded by the guard, 2 GiB).
// The exit status is 1 when anything crashed or ran over; with
// --keep, those mutants are copied to DIR (then a test input each).
//
// Choices: the real binary, not load_mesh in this process, so that a crash of the parent is seen
// as what a user would see; summary, because it reads one file and exits 0 for a bad one.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "assimp_seeds.hpp"
#include "util/run_child.hpp"

namespace fs = std::filesystem;

namespace {

using namespace meshlog::fixtures;

// ---- mutation -------------------------------------------------------------------------------

std::string mutate(std::string s, std::mt19937_64& rng) {
  auto pick = [&](size_t n) { return n == 0 ? size_t(0) : size_t(rng() % n); };
  static const char interesting_bytes[] = {'\0', '\xff', '"', '<', '>', '\x01', '\x1b', '-',
                                           'e',  '9',    ',', '{', '}', '[',    '\n',   ' '};
  static const char* interesting_numbers[] = {
      "e",   "-1",         "4294967296",           "1e308",  "0",      "99999999", "-0", "nan",
      "inf", "2147483648", "18446744073709551615", "1e-320", "3.4e39", ""};
  const int edits = 1 + int(pick(3));
  for (int e = 0; e < edits && !s.empty(); ++e) {
    switch (pick(9)) {
      case 0:  // flip bits
        for (int k = 0, n = 1 + int(pick(8)); k < n; ++k) s[pick(s.size())] ^= char(1 << pick(8));
        break;
      case 1:
        s[pick(s.size())] = interesting_bytes[pick(sizeof interesting_bytes)];
        break;
      case 2: {  // delete a span
        size_t at = pick(s.size()), n = 1 + pick(std::min<size_t>(64, s.size() - at));
        s.erase(at, n);
        break;
      }
      case 3: {  // repeat a span
        size_t at = pick(s.size()), n = 1 + pick(std::min<size_t>(256, s.size() - at));
        std::string span = s.substr(at, n);
        for (int k = 0, times = 1 + int(pick(16)); k < times; ++k) s.insert(at, span);
        break;
      }
      case 4:
      case 5: {  // a number token replaced
        std::vector<size_t> starts;
        for (size_t i = 0; i < s.size(); ++i)
          if (std::isdigit(uint8_t(s[i])) && (i == 0 || !std::isdigit(uint8_t(s[i - 1]))))
            starts.push_back(i);
        if (starts.empty()) break;
        size_t at = starts[pick(starts.size())], end = at;
        while (end < s.size() && (std::isdigit(uint8_t(s[end])) || s[end] == '.')) ++end;
        s.replace(at, end - at, interesting_numbers[pick(std::size(interesting_numbers))]);
        break;
      }
      case 6: {  // a 32-bit word set to a huge length
        if (s.size() < 4) break;
        const uint32_t words[] = {0x80000000u, 0xffffffffu, 0x7fffffffu, 0x10000u, 0};
        uint32_t w = words[pick(std::size(words))];
        size_t at = pick(s.size() - 3) & ~size_t(3);
        std::memcpy(&s[at], &w, 4);
        break;
      }
      case 7: {  // an interesting byte inserted
        // One draw per statement: the order of a call's arguments is unspecified.
        const char byte = interesting_bytes[pick(sizeof interesting_bytes)];
        s.insert(pick(s.size()), 1, byte);
        break;
      }
      default:  // cut short
        s.resize(pick(s.size()));
        break;
    }
  }
  return s;
}

// ---- running --------------------------------------------------------------------------------

constexpr double kTimeLimit = 240;  // beyond the guard's own 180 s of wall-clock time

// `git-meshlog summary <file>`, its stdout captured, its stderr thrown away.
meshlog::ChildResult summarise(const std::string& binary, const fs::path& file) {
  meshlog::ChildOptions o;
  o.argv = {binary, "summary", file.string()};
  o.out = meshlog::ChildOutput::capture;
  o.err = meshlog::ChildOutput::discard;
  o.timeout_ms = int(kTimeLimit * 1000);
  return meshlog::run_child(o);
}

struct Tally {
  int mutants = 0, ok = 0, unreadable = 0, other_exit = 0, crashed = 0, over_time = 0;
  int importer_crashed = 0, importer_limit = 0;  // of `unreadable`: what the guard caught
  double slowest = 0;
  long max_rss_kib = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int mutants = 800, jobs = 2;
  uint64_t seed = 11;
  std::string keep;
  std::string binary = (fs::path(argv[0]).parent_path() / "git-meshlog").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string_view a = argv[i];
    if (a == "--mutants")
      mutants = std::atoi(argv[i + 1]);
    else if (a == "--seed")
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--jobs")
      jobs = std::max(1, std::atoi(argv[i + 1]));
    else if (a == "--keep")
      keep = argv[i + 1];
    else if (a == "--binary")
      binary = argv[i + 1];
    else {
      std::fprintf(stderr,
                   "usage: bench-fuzz_assimp [--mutants N] [--seed S] [--jobs J] "
                   "[--keep DIR] [--binary PATH]\n");
      return 2;
    }
  }
  const fs::path dir = fs::temp_directory_path() / fmt::format("meshlog-fuzz-{}", getpid());
  fs::create_directories(dir);

  struct Seed {
    std::string format, extension, bytes;
  };
  const std::vector<Seed> seeds = {{"COLLADA", "dae", collada_seed()},
                                   {"glTF", "gltf", gltf_seed()},
                                   {"GLB", "glb", glb_seed()},
                                   {"FBX", "fbx", fbx_seed()},
                                   {"3MF", "3mf", threemf_zip(threemf_model())}};
  std::mt19937_64 rng(seed);
  std::vector<std::pair<std::string, fs::path>> work;  // format, file
  for (const Seed& s : seeds) {
    // The seed itself first: it should read.
    for (int m = 0; m <= mutants; ++m) {
      std::string bytes = s.bytes;
      if (m > 0) {
        bytes = s.format == "3MF" && rng() % 2 ? threemf_zip(mutate(threemf_model(), rng))
                                               : mutate(s.bytes, rng);
      }
      fs::path file = dir / fmt::format("{}-{:05}.{}", s.extension, m, s.extension);
      std::ofstream(file, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
      work.emplace_back(s.format, file);
    }
  }

  std::vector<std::pair<std::string, Tally>> tallies;
  for (const Seed& s : seeds) tallies.emplace_back(s.format, Tally{});
  auto tally_of = [&](const std::string& f) -> Tally& {
    for (auto& [name, t] : tallies)
      if (name == f) return t;
    std::abort();
  };
  std::vector<std::string> bad;
  std::mutex lock;  // over the tallies, `bad`, stdout and `next`
  size_t next = 0;
  const auto began = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (;;) {
      size_t i;
      {
        std::lock_guard hold(lock);
        if (next == work.size()) return;
        i = next++;
      }
      const auto& [format, file] = work[i];
      meshlog::ChildResult r = summarise(binary, file);
      std::lock_guard hold(lock);
      Tally& t = tally_of(format);
      const bool is_seed = file.stem().string().ends_with("-00000");
      if (!is_seed) ++t.mutants;
      const double seconds = r.wall_ms / 1e3;
      t.slowest = std::max(t.slowest, seconds);
      t.max_rss_kib = std::max(t.max_rss_kib, r.max_rss_kib);
      const bool crashed = r.signal != 0 && !r.timed_out;
      if (is_seed) {
        // "format …" and "parts …": the seed must read, with its parts.
        const size_t second = r.out.find('\n', r.out.find('\n') + 1);
        std::string head = r.out.substr(0, second);
        std::replace(head.begin(), head.end(), '\n', ',');
        std::printf("seed %-8s %s\n", format.c_str(), head.c_str());
      } else if (r.timed_out) {
        ++t.over_time;
      } else if (crashed) {
        ++t.crashed;
      } else if (r.exit_code != 0) {
        ++t.other_exit;
      } else if (r.out.starts_with("format ")) {
        ++t.ok;
      } else {
        ++t.unreadable;
        if (r.out.find("crashed on this file") != std::string::npos) ++t.importer_crashed;
        if (r.out.find("needed more than") != std::string::npos ||
            r.out.find("did not finish within") != std::string::npos)
          ++t.importer_limit;
      }
      if (!is_seed && (r.timed_out || crashed)) {
        bad.push_back(fmt::format("{} {} ({})", format, file.filename().string(),
                                  r.timed_out ? "over time" : strsignal(r.signal)));
        if (!keep.empty()) {
          fs::create_directories(keep);
          fs::copy_file(file, fs::path(keep) / file.filename(),
                        fs::copy_options::overwrite_existing);
        }
      }
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back(worker);
  for (std::thread& w : workers) w.join();
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();

  std::printf("\n%-8s %8s %6s %11s %8s %8s %6s %8s %10s %10s %12s\n", "format", "mutants", "ok",
              "unreadable", "(caught", "limit)", "other", "crashed", "over time", "slowest",
              "peak RSS");
  Tally all;
  for (const auto& [name, t] : tallies) {
    std::printf("%-8s %8d %6d %11d %8d %8d %6d %8d %10d %9.2fs %9ld KiB\n", name.c_str(), t.mutants,
                t.ok, t.unreadable, t.importer_crashed, t.importer_limit, t.other_exit, t.crashed,
                t.over_time, t.slowest, t.max_rss_kib);
    all.mutants += t.mutants;
    all.ok += t.ok;
    all.unreadable += t.unreadable;
    all.importer_crashed += t.importer_crashed;
    all.importer_limit += t.importer_limit;
    all.other_exit += t.other_exit;
    all.crashed += t.crashed;
    all.over_time += t.over_time;
    all.slowest = std::max(all.slowest, t.slowest);
    all.max_rss_kib = std::max(all.max_rss_kib, t.max_rss_kib);
  }
  std::printf("%-8s %8d %6d %11d %8d %8d %6d %8d %10d %9.2fs %9ld KiB\n", "all", all.mutants,
              all.ok, all.unreadable, all.importer_crashed, all.importer_limit, all.other_exit,
              all.crashed, all.over_time, all.slowest, all.max_rss_kib);
  std::printf("%.0f s in all, %d at a time, seed %llu\n", total, jobs,
              static_cast<unsigned long long>(seed));
  for (const std::string& b : bad) std::printf("bad: %s\n", b.c_str());
  fs::remove_all(dir);
  return bad.empty() ? 0 : 1;
}
