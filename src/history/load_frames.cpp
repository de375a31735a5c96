#include "history/load_frames.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <optional>
#include <unordered_map>

#include "analysis/make_keyframe.hpp"
#include "cache/keyframe_cache.hpp"
#include "io/load_mesh.hpp"
#include "util/byte_budget.hpp"
#include "util/errors.hpp"
#include "util/parallel.hpp"

namespace meshlog {

void load_frames(const std::vector<FrameSource>& sources, const AnalysisOptions& options,
                 Report& report, Progress* progress, const ReadLimits& limits,
                 KeyframeCache* cache) {
  size_t n = sources.size();
  std::vector<FrameInfo> frames(n);
  std::vector<std::optional<Keyframe>> keyframes(n);
  std::vector<std::string> cache_keys(n);

  // Each worker takes the next version; only the Keyframe outlives the worker's Mesh, so memory
  // holds at most one mesh per thread.
  // Versions with the same key (a revert, a rename) are read once: `leader[i]` is the first
  // source with i's key.
  std::vector<size_t> leader(n), todo;
  std::unordered_map<std::string, size_t> first_with_key;
  for (size_t i = 0; i < n; ++i) {
    leader[i] = i;
    if (!sources[i].key.empty() && sources[i].status.ok()) {
      auto [it, fresh] = first_with_key.emplace(sources[i].key, i);
      leader[i] = it->second;
      if (!fresh) continue;
    }
    todo.push_back(i);
  }

  // A version's bytes and its mesh are what a worker holds most of, so the versions read and
  // parsed at once are bounded by their sizes: together within the largest one's, so a history's
  // peak stays near that of its largest version alone while smaller ones still go side by side.
  // Only when they are read waits; the order of the results does not depend on it.
  std::vector<uint64_t> sizes(n, 0);
  uint64_t largest = 0;
  for (size_t i : todo) {
    if (!sources[i].status.ok() || !sources[i].size) continue;
    try {
      sizes[i] = sources[i].size();
    } catch (const std::exception&) {
      // Unbounded then: reading it says what is wrong.
    }
    largest = std::max(largest, sizes[i]);
  }
  // Below a few megabytes a version's memory is noise, and bounding it would only keep small
  // versions from being read and built side by side on every core.
  constexpr uint64_t kSmall = 8 << 20;
  const uint64_t limit = std::max(largest, kSmall);
  ByteBudget in_flight(limit);
  // A mesh and what is built from it are the rest: parsing one version (its bytes and its mesh)
  // and building another's keyframe (its mesh, the keyframe and the weld's tables) take about as
  // much as one version alone each, so they are bounded the same way, while reading a blob (one
  // thread, under the git lock) goes on beside a keyframe being built. Both parse and build run
  // on every core for a big model, so little is lost. Taken after in_flight, never before, so
  // the two cannot wait on each other.
  ByteBudget building(limit);

  SurfacePool pool;  // unchanged parts are kept once over the history
  std::atomic<size_t> finished{0};
  std::atomic<uint64_t> polygons{0};
  // Whether a version's model read files beside it (a glTF's buffers): then another version
  // with the same key (the same .gltf blob) may have other buffers, and is read on its own.
  std::vector<uint8_t> with_siblings(n, 0);
  auto load = [&](size_t i) {
    const FrameSource& src = sources[i];
    FrameInfo& f = frames[i];
    if (!src.status.ok()) {
      f.status = src.status;
      return;
    }
    if (src.empty_model) {
      f.format = "none";
      keyframes[i] = make_keyframe(Mesh{}, options);
      return;
    }
    std::string cache_key;
    try {
      if (cache && !src.key.empty() && (!src.cacheable || src.cacheable())) {
        cache_key = KeyframeCache::key(src.key, src.file_name, limits, options);
        cache_keys[i] = cache_key;
        if (std::optional<StoredKeyframe> hit = cache->find(cache_key, &pool)) {
          f.format = std::move(hit->format);
          f.warning = std::move(hit->warning);
          f.components = uint32_t(hit->keyframe.components.size());
          f.polygons = hit->keyframe.polygons;
          polygons += hit->keyframe.polygons;
          keyframes[i] = std::move(hit->keyframe);
          return;
        }
      }
      // A model made of several files (a glTF and its buffers) is not one blob's keyframe.
      bool read_siblings = false;
      SiblingReader read_sibling;
      if (src.read_sibling)
        read_sibling = [&](std::string_view name) {
          read_siblings = true;
          with_siblings[i] = 1;  // also when reading it fails: a missing buffer, say
          return src.read_sibling(name);
        };
      ByteBudget::Hold hold = in_flight.take(sizes[i]);
      FrameBytes read = src.read();
      if (!read.status.ok()) {
        f.status = std::move(read.status);
        return;
      }
      ByteBudget::Hold mesh_hold = building.take(sizes[i]);
      LoadResult loaded = load_mesh_from(read.bytes, src.file_name, read_sibling, limits);
      read.bytes = Bytes();
      hold.release();
      if (!loaded.ok()) {
        f.status = {FrameStatus::Kind::unreadable, loaded.error};
        return;
      }
      f.format = loaded.mesh.format;
      f.warning = loaded.warning;
      Keyframe k = make_keyframe(loaded.mesh, options, &pool);
      loaded = LoadResult{};  // the mesh goes before the keyframe is written to the cache
      mesh_hold.release();
      if (!cache_key.empty() && !read_siblings) cache->store(cache_key, {k, f.format, f.warning});
      f.components = uint32_t(k.components.size());
      f.polygons = k.polygons;
      polygons += k.polygons;
      keyframes[i] = std::move(k);
    } catch (const FatalError&) {
      throw;  // parallel_for rethrows the first, once every version is done
    } catch (const std::bad_alloc&) {
      f.status = {FrameStatus::Kind::unreadable, "out of memory while loading"};
    } catch (const std::exception& e) {
      // One bad version must not stop the history: mark it and go on.
      f.status = {FrameStatus::Kind::unreadable, e.what()};
    }
  };
  parallel_for(todo.size(), [&](size_t t) {
    struct Tick {  // after each version, whichever way it ends
      std::atomic<size_t>& finished;
      Progress* progress;
      size_t total;
      std::atomic<uint64_t>& polygons;
      ~Tick() {
        size_t done = finished.fetch_add(1) + 1;
        if (progress) progress->update(done, total, polygons.load());
      }
    } tick{finished, progress, todo.size(), polygons};
    load(todo[t]);
  });
  std::vector<size_t> again;
  for (size_t i = 0; i < n; ++i) {
    if (leader[i] != i && with_siblings[leader[i]]) {
      sizes[i] = sizes[leader[i]];  // the same blob
      leader[i] = i;
      again.push_back(i);
    }
  }
  parallel_for(again.size(), [&](size_t t) { load(again[t]); });

  for (size_t i = 0; i < n; ++i) {
    if (leader[i] != i) {
      FrameInfo copy = frames[leader[i]];
      frames[i] = std::move(copy);
    }
    frames[i].name = sources[i].name;
    if (i > 0) {  // a straight history unless the caller knows the graph (read_history)
      frames[i].base = int32_t(i - 1);
      frames[i].parents = {uint32_t(i - 1)};
    }
  }
  report.frames = std::move(frames);
  // A keyframe is moved into the report by the last version that has it, copied by the others.
  std::vector<size_t> last_use(n, 0);
  for (size_t i = 0; i < n; ++i) last_use[leader[i]] = i;
  report.keyframes.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    std::optional<Keyframe>& k = keyframes[leader[i]];
    if (!k) continue;
    report.analysed.push_back(uint32_t(i));
    report.cache_keys.push_back(cache_keys[leader[i]]);
    if (last_use[leader[i]] == i)
      report.keyframes.push_back(std::move(*k));
    else
      report.keyframes.push_back(*k);
  }
}

}  // namespace meshlog
