// bench-table2: the engine's speed at the scale of the paper's Table 2 (3D Timeline, Doboš et al.
// 2014, §7), on generated sequences of the same frame, polygon and component counts.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "analysis/build_flows.hpp"
#include "analysis/correspond.hpp"
#include "analysis/detect_operations.hpp"
#include "analysis/make_keyframe.hpp"
#include "generate_sequence.hpp"

using namespace meshlog;

namespace {

struct Row {
  const char* name;
  uint32_t frames;
  uint64_t polygons, components;          // totals over all frames, as the paper counts them
  double paper_corr, paper_analysis, paper_throughput;  // ms, ms, components/s
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Generates with about `parts` parts per frame: the bases meet a wanted count only roughly, so
// one proportional correction follows. Small counts use the furniture base (no floor grid).
GeneratedSequence generate_near(GenerateOptions options, uint32_t parts) {
  options.base = parts < 150 ? BaseModel::furniture : BaseModel::building;
  options.parts = std::max(10u, parts);
  GenerateOptions probe = options;
  probe.frames = 1;
  size_t got = generate_sequence(probe).parts[0].size();
  options.parts = std::max<uint32_t>(10, static_cast<uint32_t>(
                                             static_cast<double>(options.parts) * parts / got));
  return generate_sequence(options);
}

}  // namespace

int main() {
  const std::vector<Row> rows = {
      {"Medieval", 6, 16005, 510, 51, 40, 5604},
      {"Engine", 55, 3414103, 2460, 1435, 512, 1264},
      {"Cruciform", 74, 924123, 23695, 74712, 1140, 312},
      {"Portico", 158, 2442104, 3622, 1908, 784, 1346},
      {"Character", 9, 7609539, 189, 6685, 1875, 22},
  };
  std::printf("%-10s %6s %10s %10s %10s %10s %9s %12s | %10s %10s %9s %8s\n", "row", "frames",
              "polygons", "components", "segment ms", "corr ms", "anal. ms", "components/s",
              "paper corr", "paper anal", "paper c/s", "speed-up");
  bool all_fast = true;
  for (const Row& row : rows) {
    GenerateOptions options;
    options.seed = 2014;
    options.frames = row.frames;
    options.polygons_per_part = static_cast<uint32_t>(row.polygons / row.components);
    options.max_edits = 3;
    GeneratedSequence s = generate_near(options, static_cast<uint32_t>(row.components / row.frames));
    uint64_t polygons = 0, components = 0;
    for (size_t f = 0; f < s.frames.size(); ++f) {
      polygons += s.frames[f].triangles.size();
      components += s.parts[f].size();
    }
    auto start = std::chrono::steady_clock::now();
    std::vector<Keyframe> frames;
    for (const auto& mesh : s.frames) frames.push_back(make_keyframe(mesh));
    double segment = ms_since(start);
    start = std::chrono::steady_clock::now();
    Correspondence correspondence = correspond(frames);
    double corr = ms_since(start);
    start = std::chrono::steady_clock::now();
    Timeline timeline = build_flows(frames, correspondence);
    detect_operations(frames, timeline);
    double analysis = ms_since(start);
    double throughput = components / std::max(1e-6, corr + analysis) * 1000;
    double speedup = throughput / row.paper_throughput;
    all_fast = all_fast && speedup >= 20;
    std::printf("%-10s %6u %10llu %10llu %10.1f %10.1f %9.1f %12.0f | %10.0f %10.0f %9.0f %7.0fx\n",
                row.name, row.frames, static_cast<unsigned long long>(polygons),
                static_cast<unsigned long long>(components), segment, corr, analysis, throughput,
                row.paper_corr, row.paper_analysis, row.paper_throughput, speedup);
    if (std::string(row.name) == "Cruciform" && corr + analysis >= 2000) all_fast = false;
  }
  // Two frames of 20,000 parts: the second a random permutation of the first plus small edits.
  GenerateOptions pair;
  pair.seed = 20000;
  pair.frames = 2;
  pair.shuffle_order = true;
  pair.still_probability = 0;
  GeneratedSequence s = generate_near(pair, 20000);
  std::vector<Keyframe> frames;
  for (const auto& mesh : s.frames) frames.push_back(make_keyframe(mesh));
  auto start = std::chrono::steady_clock::now();
  Correspondence correspondence = correspond(frames);
  double corr = ms_since(start);
  std::printf("%-10s %6zu %10zu %10zu %10s %10.1f\n", "pair-20k", s.frames.size(),
              s.frames[0].triangles.size() + s.frames[1].triangles.size(),
              s.parts[0].size() + s.parts[1].size(), "", corr);
  std::printf("target (>= 20x the paper's throughput on every row, Cruciform < 2 s): %s\n",
              all_fast ? "met" : "NOT met");
  return 0;
}
