// select_components: `git meshlog check --part <selector>` -> the parts of the known-good
// version it names, with a flow id numbered as the log up to that version numbers it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/options.hpp"
#include "cache/keyframe_cache.hpp"
#include "git/repository.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// The known-good version of the file a check watches.
struct KnownGood {
  std::string path;      // in the repository
  std::string revision;  // as the user named it (--against); walked from for a flow id
  std::string blob;      // the file's blob id at `revision`
  const Keyframe* keyframe = nullptr;  // its keyframe (load_frames), never null
};

struct SelectedComponent {
  uint32_t component = 0;        // an index into the known-good keyframe's components
  std::optional<uint32_t> flow;  // the flow id, when the selector was one
  std::string name;              // the part's source name; empty when it has none
};

// selector: a flow id ("12", as `git meshlog <revision> -- <path>` numbers the parts, with the
// same `options`), a source name (every part of that name), or "@x,y,z" (the part whose
// centroid is nearest that point, in the file's units). Returns the parts in ascending order of
// component. Only a flow id reads the history (read_history from good.revision, with lfs_fetch,
// limits and cache as read_history takes them); its newest version must be good.blob.
// Throws FatalError when nothing matches, listing what would (usage error 129 for a malformed
// point).
std::vector<SelectedComponent> select_components(const Repository& repo, const KnownGood& good,
                                                 const std::string& selector,
                                                 const AnalysisOptions& options, bool lfs_fetch,
                                                 const ReadLimits& limits, KeyframeCache* cache);

}  // namespace meshlog
