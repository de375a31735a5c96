#include "cli/load_frames.hpp"

#include <atomic>
#include <cstdio>
#include <exception>
#include <optional>
#include <unordered_map>

#include "analysis/make_keyframe.hpp"
#include "io/load_mesh.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"
#include "util/parallel.hpp"

namespace meshlog {

void load_frames(const std::vector<FrameSource>& sources, const AnalysisOptions& options,
                 Report& report, Progress* progress, const ReadLimits& limits) {
  size_t n = sources.size();
  std::vector<FrameInfo> frames(n);
  std::vector<std::optional<Keyframe>> keyframes(n);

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

  std::atomic<size_t> finished{0};
  std::atomic<uint64_t> polygons{0};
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
    size_t i = todo[t];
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
    try {
      FrameBytes read = src.read();
      if (!read.status.ok()) {
        f.status = std::move(read.status);
        return;
      }
      LoadResult loaded = load_mesh(read.bytes, src.file_name, src.read_sibling, limits);
      read.bytes = std::string();
      if (!loaded.ok()) {
        f.status = {FrameStatus::Kind::unreadable, loaded.error};
        return;
      }
      f.format = loaded.mesh.format;
      f.warning = loaded.warning;
      Keyframe k = make_keyframe(loaded.mesh, options);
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
  });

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
  for (size_t i = 0; i < n; ++i) {
    const std::optional<Keyframe>& k = keyframes[leader[i]];
    if (!k) continue;
    report.analysed.push_back(uint32_t(i));
    report.keyframes.push_back(*k);
  }
}

void print_frame_warnings(const Report& report) {
  for (const FrameInfo& f : report.frames)
    if (!f.warning.empty() && !f.context)
      std::fprintf(stderr, "warning: %s: %s\n", escape_text(f.name).c_str(),
                   escape_text(f.warning).c_str());
}

}  // namespace meshlog
