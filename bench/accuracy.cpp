// bench-accuracy: the accuracy suites of tests/analysis/test_engine_accuracy.cpp on other samples:
// the same mixes of edits with every seed moved by each offset given (default 0 1000 2000 3000
// 4000; 0 is the sample the tests assert on). Prints each sample's overall precision and recall
// and the pooled per-op table of each suite.
// --list N also prints the first N misses and false reports of each suite.
//   bench-accuracy [--models DIR] [--list N] [offset...]
#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "accuracy_suites.hpp"

using namespace meshlog;

int main(int argc, char** argv) {
  std::filesystem::path models = MESHLOG_SHARED_DIR "/data/models";
  std::vector<uint64_t> offsets;
  size_t listed = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--models" && i + 1 < argc) {
      models = argv[++i];
      continue;
    }
    if (arg == "--list" && i + 1 < argc) {
      listed = std::strtoul(argv[++i], nullptr, 10);
      continue;
    }
    uint64_t value = 0;
    const auto [end, error] = std::from_chars(arg.data(), arg.data() + arg.size(), value);
    if (error != std::errc() || end != arg.data() + arg.size()) {
      std::fprintf(stderr, "usage: bench-accuracy [--models DIR] [--list N] [offset...]\n");
      return 2;
    }
    offsets.push_back(value);
  }
  if (offsets.empty()) offsets = {0, 1000, 2000, 3000, 4000};
  struct Suite {
    const char* name;
    std::vector<GenerateOptions> sequences;
    Rules rules;
  };
  const Suite suites[] = {{"paper's edits", suite(models), Rules{}},
                          {"issue 7's edits", issue7_suite(models), Rules{1e-3, true}}};
  for (const Suite& s : suites) {
    Tally pooled;
    fmt::print("{} ({} sequences per sample)\n", s.name, s.sequences.size());
    for (uint64_t offset : offsets) {
      const Tally tally = run_suite(s.sequences, s.rules, offset);
      const Score all = total(tally);
      fmt::print("  seeds +{:<5}  operations {:>5}  precision {:.3f}  recall {:.3f}\n", offset,
                 all.truth, ratio(all.matched, all.reported), ratio(all.matched, all.truth));
      add(pooled, tally);
    }
    const std::string table = report(pooled, listed);
    fmt::print("pooled:\n{}\n", listed > 0 ? table : table.substr(0, table.find("misses")));
  }
}
