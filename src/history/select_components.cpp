#include "history/select_components.hpp"

#include <fmt/format.h>

#include <cassert>
#include <charconv>
#include <set>

#include "git/walk_history.hpp"
#include "history/read_history.hpp"
#include "history/select_part.hpp"
#include "util/errors.hpp"

namespace meshlog {

namespace {

std::string name_of(const Keyframe& k, uint32_t c) {
  const std::string* name = k.name_of(c);
  return name ? *name : "";
}

SelectedComponent selected(const Keyframe& k, uint32_t c, std::optional<uint32_t> flow) {
  return {c, flow, name_of(k, c)};
}

}  // namespace

std::vector<SelectedComponent> select_components(const Repository& repo, const KnownGood& good,
                                                 const std::string& selector,
                                                 const AnalysisOptions& options, bool lfs_fetch,
                                                 const ReadLimits& limits, KeyframeCache* cache) {
  assert(good.keyframe);
  const Keyframe& k = *good.keyframe;
  std::vector<SelectedComponent> out;
  if (selector.starts_with("@")) {
    std::optional<Vec3> p = parse_point(std::string_view(selector).substr(1));
    if (!p) throw usage_error(fmt::format("--part '{}': expected @x,y,z", selector));
    const int64_t pick = nearest_part(k, *p);
    if (pick < 0)
      throw fatal(fmt::format("--part: '{}' at {} has no parts", good.path, good.revision));
    out.push_back(selected(k, uint32_t(pick), std::nullopt));
    return out;
  }
  uint32_t id = 0;
  auto [end, ec] = std::from_chars(selector.data(), selector.data() + selector.size(), id);
  if (ec == std::errc() && end == selector.data() + selector.size()) {
    // Flow ids depend on the history (§5 orders rows by first frame and length), so the id is
    // the one the log up to the known-good version prints (with the same meshlog.* settings);
    // its newest version is the known-good one.
    WalkOptions walk;
    walk.revisions = {good.revision};
    walk.path = good.path;
    Report history = read_history(repo, walk, options, lfs_fetch, nullptr, limits, cache);
    // The newest keyframe must be the known-good version itself for its component indices to
    // be those of `good`.
    if (history.keyframes.empty() || !history.frames.back().status.ok() ||
        history.frames.back().blob != good.blob)
      throw fatal(fmt::format("--part {}: cannot number the parts of '{}' at {}", id, good.path,
                              good.revision));
    const Timeline& t = history.timeline;
    size_t newest = history.keyframes.size() - 1;
    for (size_t c = 0; c < t.flow_of[newest].size(); ++c)
      if (t.flow_of[newest][c] == id) out.push_back(selected(k, uint32_t(c), id));
    if (out.empty())
      throw fatal(
          fmt::format("--part {}: no such part in '{}' at {} (ids run from 1 to {}; see "
                      "`git meshlog {} -- {}`)",
                      id, good.path, good.revision, t.flows.size(), good.revision, good.path));
    return out;
  }
  std::set<std::string> names;
  for (size_t c = 0; c < k.components.size(); ++c) {
    std::string n = name_of(k, uint32_t(c));
    if (n == selector) out.push_back(selected(k, uint32_t(c), std::nullopt));
    if (!n.empty()) names.insert(n);
  }
  if (out.empty()) {
    std::string known = list_names(names);
    throw fatal(fmt::format("--part '{}': no part of '{}' at {} has that name{}", selector,
                            good.path, good.revision,
                            known.empty() ? " (the file names no parts)" : "; names: " + known));
  }
  return out;
}

}  // namespace meshlog
