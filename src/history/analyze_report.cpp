#include "history/analyze_report.hpp"

#include <algorithm>
#include <cassert>
#include <iterator>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "analysis/analyze.hpp"
#include "analysis/comparison_memo.hpp"
#include "analysis/correspond.hpp"
#include "analysis/match_memo.hpp"
#include "analysis/unit_exponent.hpp"
#include "util/union_find.hpp"

namespace meshlog {

namespace {

// Keyframe indices, oldest first, each one's step taken from the one before it. The first may
// be a fork point that an earlier chain analyses too.
using Chain = std::vector<uint32_t>;

// A part of a merge (keyframe, component) and the part of another parent that it continues.
struct MergeLink {
  std::pair<uint32_t, uint32_t> merge, parent;
};

// The timelines of the chains as one: a part in a frame that two chains share (a fork point) is
// one flow in both, flows ordered as build_flows orders them (§5), events by frame, flow, op.
// A merge's part that is new against the first parent but continues a part of another parent
// (`links`) joins that part's flow, when the two flows have no frame in common.
Timeline join_chains(const std::vector<Keyframe>& keyframes, const std::vector<Chain>& chains,
                     const std::vector<Timeline>& parts, const std::vector<MergeLink>& links) {
  std::vector<uint32_t> offset(chains.size() + 1, 0);  // first node of each chain's flows
  for (size_t c = 0; c < chains.size(); ++c)
    offset[c + 1] = offset[c] + uint32_t(parts[c].flows.size());
  UnionFind flows(offset.back());
  std::vector<std::vector<int64_t>> node_at(keyframes.size());
  for (size_t k = 0; k < keyframes.size(); ++k)
    node_at[k].assign(keyframes[k].components.size(), -1);
  for (size_t c = 0; c < chains.size(); ++c) {
    for (size_t f = 0; f < parts[c].flows.size(); ++f) {
      for (auto [frame, component] : parts[c].flows[f].components) {
        int64_t& node = node_at[chains[c][frame]][component];
        if (node < 0)
          node = offset[c] + f;
        else
          flows.join(uint32_t(node), uint32_t(offset[c] + f));
      }
    }
  }
  if (!links.empty()) {
    std::map<uint32_t, std::vector<uint32_t>> frames_of;  // root -> its frames, ascending
    for (size_t k = 0; k < keyframes.size(); ++k)
      for (int64_t node : node_at[k])
        if (node >= 0) {
          std::vector<uint32_t>& frames = frames_of[flows.find(uint32_t(node))];
          if (frames.empty() || frames.back() != k) frames.push_back(uint32_t(k));
        }
    for (const MergeLink& link : links) {
      int64_t a = node_at[link.merge.first][link.merge.second];
      int64_t b = node_at[link.parent.first][link.parent.second];
      if (a < 0 || b < 0) continue;
      uint32_t ra = flows.find(uint32_t(a)), rb = flows.find(uint32_t(b));
      std::vector<uint32_t>& fa = frames_of[ra];
      std::vector<uint32_t>& fb = frames_of[rb];
      if (ra == rb || fa.front() != link.merge.first) continue;  // not new at the merge
      std::vector<uint32_t> both;
      std::set_intersection(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(both));
      if (!both.empty()) continue;
      std::vector<uint32_t> joined;
      std::merge(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(joined));
      flows.join(ra, rb);
      frames_of[flows.find(ra)] = std::move(joined);
    }
  }
  std::map<uint32_t, Flow> by_root;
  for (size_t k = 0; k < keyframes.size(); ++k)
    for (size_t component = 0; component < node_at[k].size(); ++component)
      if (node_at[k][component] >= 0)
        by_root[flows.find(uint32_t(node_at[k][component]))].components.push_back(
            {uint32_t(k), uint32_t(component)});
  std::vector<std::pair<uint32_t, Flow>> sorted(by_root.begin(), by_root.end());
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) {
    const auto& [fa, ca] = a.second.components.front();
    const auto& [fb, cb] = b.second.components.front();
    if (fa != fb) return fa < fb;
    if (a.second.components.size() != b.second.components.size())
      return a.second.components.size() > b.second.components.size();
    return ca < cb;
  });
  std::vector<uint32_t> id_of_root(offset.back(), 0);
  Timeline whole;
  whole.flow_of.resize(keyframes.size());
  for (size_t k = 0; k < keyframes.size(); ++k) whole.flow_of[k].assign(node_at[k].size(), 0);
  for (auto& [root, flow] : sorted) {
    flow.id = flow.group = uint32_t(whole.flows.size() + 1);
    id_of_root[root] = flow.id;
    const auto& [last_frame, last_component] = flow.components.back();
    const Keyframe& newest = keyframes[last_frame];
    if (const std::string* name = newest.name_of(last_component)) flow.name = *name;
    for (auto [k, component] : flow.components) whole.flow_of[k][component] = flow.id;
    whole.flows.push_back(std::move(flow));
  }
  auto global_id = [&](size_t c, uint32_t local_id) {
    return id_of_root[flows.find(offset[c] + local_id - 1)];
  };
  whole.restores.assign(keyframes.size(), -1);
  for (size_t c = 0; c < chains.size(); ++c) {
    for (const Flow& flow : parts[c].flows) {
      Flow& joined = whole.flows[global_id(c, flow.id) - 1];
      if (flow.group != flow.id && joined.group == joined.id)
        joined.group = global_id(c, flow.group);
    }
    for (Event e : parts[c].events) {
      e.frame = chains[c][e.frame];
      e.flow = global_id(c, e.flow);
      if (e.template_flow >= 0) e.template_flow = int32_t(global_id(c, uint32_t(e.template_flow)));
      whole.events.push_back(std::move(e));
    }
    for (size_t f = 1; f < parts[c].restores.size(); ++f)
      if (parts[c].restores[f] >= 0)
        whole.restores[chains[c][f]] = int32_t(chains[c][size_t(parts[c].restores[f])]);
  }
  std::stable_sort(whole.events.begin(), whole.events.end(), [](const Event& a, const Event& b) {
    if (a.frame != b.frame) return a.frame < b.frame;
    if (a.flow != b.flow) return a.flow < b.flow;
    return a.op < b.op;
  });
  return whole;
}

// analyze_report without the cache.
void analyze_graph(Report& report, const AnalysisOptions& options) {
  report.timeline = Timeline{};
  // Versions compared in different units would read as scaled by a power of two.
  express_in_common_unit(report.keyframes);
  const size_t n = report.keyframes.size();
  std::vector<int32_t> key_of(report.frames.size(), -1);
  for (size_t k = 0; k < n; ++k) key_of[report.analysed[k]] = int32_t(k);

  // Each step is from the nearest analysed version along the bases; a chain goes on while each
  // frame steps from the chain's last one, and a frame that steps from the middle of a chain
  // (the first commit of a branch) starts a new chain at that fork point.
  std::vector<Chain> chains;
  std::vector<int32_t> chain_ending_at(n, -1);
  for (size_t k = 0; k < n; ++k) {
    FrameInfo& frame = report.frames[report.analysed[k]];
    int32_t from = frame.base;
    while (from >= 0 && key_of[size_t(from)] < 0) {
      assert(report.frames[size_t(from)].base < from);
      frame.readded = frame.readded || report.frames[size_t(from)].status.deleted();
      from = report.frames[size_t(from)].base;
    }
    frame.step_from = from;
    int32_t chain;
    if (from < 0) {
      chain = int32_t(chains.size());
      chains.push_back({uint32_t(k)});
    } else if (int32_t at = key_of[size_t(from)]; chain_ending_at[size_t(at)] >= 0) {
      chain = chain_ending_at[size_t(at)];
      chain_ending_at[size_t(at)] = -1;
      chains[size_t(chain)].push_back(uint32_t(k));
    } else {
      chain = int32_t(chains.size());
      chains.push_back({uint32_t(at), uint32_t(k)});
    }
    chain_ending_at[k] = chain;
  }
  if (chains.size() == 1) {  // a straight history: no copy, no join
    report.timeline = analyze(report.keyframes, options);
    return;
  }
  std::vector<Timeline> parts;
  for (const Chain& chain : chains) {
    std::vector<Keyframe> frames;
    for (uint32_t k : chain) frames.push_back(report.keyframes[k]);
    parts.push_back(analyze(frames, options));
  }
  // A merge's step is from its first parent; its other parents only say which of its parts
  // continue theirs (the correspondence alone: no events come from these pairs).
  std::vector<MergeLink> links;
  for (size_t k = 0; k < n; ++k) {
    const FrameInfo& merge = report.frames[report.analysed[k]];
    for (size_t p = 1; p < merge.parents.size(); ++p) {
      int32_t from = int32_t(merge.parents[p]);
      while (from >= 0 && key_of[size_t(from)] < 0) from = report.frames[size_t(from)].base;
      if (from < 0) continue;
      const uint32_t at = uint32_t(key_of[size_t(from)]);
      Correspondence pair = correspond({report.keyframes[at], report.keyframes[k]}, options);
      for (size_t c = 0; c < pair.pred[1].size(); ++c)
        if (pair.pred[1][c].ok())
          links.push_back({{uint32_t(k), uint32_t(c)}, {at, uint32_t(pair.pred[1][c].component)}});
    }
  }
  report.timeline = join_chains(report.keyframes, chains, parts, links);
}

}  // namespace

void analyze_report(Report& report, const AnalysisOptions& options, KeyframeCache* cache) {
  if (!cache) return analyze_graph(report, options);
  ComparisonMemo memo;
  MatchMemo matches;
  for (const std::string& key : report.cache_keys) {
    if (key.empty()) continue;
    const std::string comparisons = KeyframeCache::comparisons_key(key);
    std::optional<Bytes> bytes = cache->read(comparisons);
    if (bytes && !memo.decode(*bytes)) cache->erase(comparisons);
    const std::string matched = KeyframeCache::matches_key(key);
    bytes = cache->read(matched);
    if (bytes && !matches.decode(*bytes)) cache->erase(matched);
  }
  {
    UseComparisonMemo use(&memo);
    UseMatchMemo use_matches(&matches);
    analyze_graph(report, options);
  }
  // Each comparison is kept once, with the newest keyframe that has its new surface (an
  // unchanged part's surface is in many): a full run reads each once, and the newest version,
  // in every window of the log (-n), has it. A file is rewritten only when it gains something.
  const size_t n = std::min(report.keyframes.size(), report.cache_keys.size());
  if (memo.any_fresh()) {  // else there is nothing to store
    std::unordered_map<uint64_t, size_t> owner;
    for (size_t k = 0; k < n; ++k)
      if (!report.cache_keys[k].empty())
        for (const auto& surface : report.keyframes[k].surfaces)
          if (surface->content) owner[surface->content] = k;
    std::vector<std::unordered_set<uint64_t>> owned(n);
    for (const auto& [content, k] : owner) owned[k].insert(content);
    for (size_t k = 0; k < n; ++k) {
      if (owned[k].empty()) continue;
      if (std::optional<std::string> bytes = memo.encode(owned[k], true))
        cache->write(KeyframeCache::comparisons_key(report.cache_keys[k]), *bytes);
    }
  }
  // Each frame pair's match is kept with its newer keyframe, the newest of those with the same
  // digest (a version restored later has the same).
  std::unordered_map<uint64_t, size_t> newest;
  const bool matched_now = matches.any_fresh();  // else there is nothing to store
  for (size_t k = 0; k < n && matched_now; ++k)
    if (!report.cache_keys[k].empty())
      if (const uint64_t digest = match_digest(report.keyframes[k])) newest[digest] = k;
  for (const auto& [digest, k] : newest)
    if (std::optional<std::string> bytes = matches.encode({digest}, true))
      cache->write(KeyframeCache::matches_key(report.cache_keys[k]), *bytes);
}

}  // namespace meshlog
