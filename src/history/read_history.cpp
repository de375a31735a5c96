#include "history/read_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <unordered_map>
#include <unordered_set>

#include "git/fetch_missing.hpp"
#include "git/read_blob.hpp"
#include "git/read_tree_file.hpp"
#include "history/analyze_report.hpp"
#include "history/load_frames.hpp"
#include "history/resolve_lfs.hpp"
#include "util/parallel.hpp"

namespace meshlog {

std::string iso_date(int64_t time, int offset_minutes) {
  time_t t = time_t(time + int64_t(offset_minutes) * 60);
  std::tm tm{};
  gmtime_r(&t, &tm);
  int off = offset_minutes < 0 ? -offset_minutes : offset_minutes;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}{}{:02}:{:02}", tm.tm_year + 1900,
                     tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec,
                     offset_minutes < 0 ? '-' : '+', off / 60, off % 60);
}

SiblingReader tree_siblings(const Repository& repo, std::mutex& git_lock, std::string commit,
                            const std::string& path) {
  size_t slash = path.rfind('/');
  std::string dir = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  return [&repo, &git_lock, commit = std::move(commit), dir](std::string_view rel) {
    const auto lock = lock_waiting(git_lock);
    return read_tree_file(repo, commit, dir + std::string(rel));
  };
}

// The blobs of the versions that the object database lacks, after asking a partial clone's
// promisor remotes for them in one batch (telling the user on stderr; git shows its progress).
static std::unordered_set<std::string> fetch_missing_blobs(const Repository& repo,
                                                           const std::vector<Version>& versions) {
  std::vector<std::string> blobs;
  for (const Version& v : versions)
    if (v.kind != VersionKind::deleted) blobs.push_back(v.blob_id);
  std::sort(blobs.begin(), blobs.end());
  blobs.erase(std::unique(blobs.begin(), blobs.end()), blobs.end());
  std::vector<std::string> missing = missing_objects(repo, blobs);
  std::vector<std::string> remotes = promisor_remotes(repo);
  if (!missing.empty() && !remotes.empty()) {
    std::fprintf(stderr, "Fetching %zu missing version%s of the file from the promisor remote '%s'\n",
                 missing.size(), missing.size() == 1 ? "" : "s", remotes.front().c_str());
    missing = fetch_missing_objects(repo, missing);
    if (!missing.empty())
      std::fprintf(stderr, "warning: %zu version%s could not be fetched; they are marked missing\n",
                   missing.size(), missing.size() == 1 ? "" : "s");
  }
  return {missing.begin(), missing.end()};
}

// One line on a version whose blob is not in the repository.
static std::string missing_hint(const Repository& repo, const std::string& blob) {
  std::vector<std::string> remotes = promisor_remotes(repo);
  if (remotes.empty())
    return fmt::format("blob {} is not in the repository (`git fsck` lists what is missing)",
                       blob.substr(0, 12));
  return fmt::format("blob {} is not in this partial clone and '{}' did not send it; run again "
                     "when '{}' can be reached",
                     blob.substr(0, 12), remotes.front(), remotes.front());
}

Report read_history(const Repository& repo, const WalkOptions& walk, const AnalysisOptions& options,
                    bool lfs_fetch, Progress* progress, const ReadLimits& limits,
                    KeyframeCache* cache) {
  std::vector<Version> versions = walk_history(repo, walk);
  std::unordered_set<std::string> missing = fetch_missing_blobs(repo, versions);
  LfsStore store = lfs_store(repo);
  if (lfs_fetch) {
    // Once, up front, for exactly the versions walked: a pointer is read only when the blob is
    // pointer-sized, so models not in LFS cost one object header each.
    std::vector<LfsCandidate> candidates;
    for (const Version& v : versions)
      if (v.kind != VersionKind::deleted && !missing.count(v.blob_id))
        candidates.push_back({{v.commit_id, v.path}, blob_lfs_pointer(repo, v.blob_id)});
    fetch_lfs_objects(repo, store, candidates);
  }
  // libgit2 objects may be read from several threads, but one lock keeps the reads simple and
  // they are a small part of the time next to segmentation.
  std::mutex git_lock;
  std::vector<FrameSource> sources;
  for (const Version& v : versions) {
    FrameSource src;
    src.name = v.short_id;
    src.file_name = v.path;
    if (v.kind == VersionKind::deleted) {
      src.status = {FrameStatus::Kind::deleted, "the commit removed the file"};
    } else if (missing.count(v.blob_id)) {
      src.status = {FrameStatus::Kind::missing, missing_hint(repo, v.blob_id)};
    } else if (v.symlink) {
      // The blob holds the link's target; reading it as a model said "no triangles".
      std::string target;
      {
        const auto lock = lock_waiting(git_lock);
        if (blob_size(repo, v.blob_id) <= 4096) target = std::string(read_blob(repo, v.blob_id));
      }
      src.status = {FrameStatus::Kind::symlink,
                    fmt::format("a symbolic link to '{}', not a model file; name the file it "
                                "points to",
                                target)};
    } else {
      src.key = v.blob_id;
      src.read = [&repo, &git_lock, &store, &limits, blob = v.blob_id]() -> FrameBytes {
        Bytes bytes;
        {
          const auto lock = lock_waiting(git_lock);
          std::string why = size_limit_error(blob_size(repo, blob), limits);
          if (!why.empty()) return FrameStatus{FrameStatus::Kind::unreadable, why};
          bytes = read_blob(repo, blob);
        }
        return resolve_lfs(std::move(bytes), store);
      };
      src.size = [&repo, &git_lock, blob = v.blob_id] {
        const auto lock = lock_waiting(git_lock);
        return blob_size(repo, blob);
      };
      src.cacheable = [&repo, &git_lock, &store, blob = v.blob_id] {
        const auto lock = lock_waiting(git_lock);
        std::optional<LfsPointer> pointer = blob_lfs_pointer(repo, blob);
        return !pointer || lfs_object_present(store, *pointer);
      };
      src.read_sibling = tree_siblings(repo, git_lock, v.commit_id, v.path);
    }
    sources.push_back(std::move(src));
  }

  Report report;
  load_frames(sources, options, report, progress, limits, cache);
  std::unordered_map<std::string, uint32_t> frame_of;  // commit id -> frame
  for (size_t i = 0; i < versions.size(); ++i) frame_of.emplace(versions[i].commit_id, uint32_t(i));
  for (size_t i = 0; i < versions.size(); ++i) {
    const Version& v = versions[i];
    FrameInfo& f = report.frames[i];
    f.name = v.short_id + " " + v.path;
    f.commit = v.commit_id;
    f.short_id = v.short_id;
    f.blob = v.blob_id;
    f.path = v.path;
    f.renamed_from = v.renamed_from;
    f.author = fmt::format("{} <{}>", v.author_name, v.author_email);
    f.date = iso_date(v.author_time, v.author_offset);
    f.subject = v.subject;
    f.merge = v.merge;
    f.shallow = v.shallow;
    // Parents outside the versions read (-n, a range) are not frames: they are left out.
    f.parents.clear();
    for (const std::string& parent : v.parents)
      if (auto it = frame_of.find(parent); it != frame_of.end()) f.parents.push_back(it->second);
    auto base = frame_of.find(v.base);
    f.base = base != frame_of.end() ? int32_t(base->second) : -1;
    f.base_unread = !v.base.empty() && base == frame_of.end();
  }
  analyze_report(report, options, cache);
  return report;
}

}  // namespace meshlog
