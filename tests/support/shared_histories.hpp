// The real model histories in ../shared/data/histories: each bundle's model file, every version
// of it that `git log` lists (deletions left out), oldest first — for tests that analyse them.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace meshlog::test {

// The folder of the bundles (it may be absent: tests skip then).
std::filesystem::path shared_histories();

struct BundleVersions {
  std::string path;                  // the model file in the repository
  std::vector<std::string> commits;  // full ids, oldest first
  std::vector<std::string> bytes;    // the file at each commit
};

// Clones `bundle` into a temporary directory (removed again), finds the model file — `path`, or
// when empty the repository's one file with a model extension (.stl .obj .ply .off) — and reads
// every version git log lists for it. Nothing when a git command fails or no model is found.
std::optional<BundleVersions> read_bundle(const std::filesystem::path& bundle,
                                          const std::string& path = "");

}  // namespace meshlog::test
