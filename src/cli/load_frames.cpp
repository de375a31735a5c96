#include "cli/load_frames.hpp"

#include <atomic>
#include <exception>
#include <optional>
#include <thread>
#include <unordered_map>

#include "analysis/make_keyframe.hpp"
#include "io/load_mesh.hpp"
#include "util/errors.hpp"

namespace meshlog {

void load_frames(const std::vector<FrameSource>& sources, const AnalysisOptions& options,
                 Report& report, Progress* progress, const ReadLimits& limits) {
  size_t n = sources.size();
  std::vector<FrameInfo> frames(n);
  std::vector<std::optional<Keyframe>> keyframes(n);
  std::vector<std::exception_ptr> failures(n);

  // Each worker takes the next version; only the Keyframe outlives the worker's Mesh, so memory
  // holds at most one mesh per thread.
  // Versions with the same key (a revert, a rename) are read once: `leader[i]` is the first
  // source with i's key.
  std::vector<size_t> leader(n), todo;
  std::unordered_map<std::string, size_t> first_with_key;
  for (size_t i = 0; i < n; ++i) {
    leader[i] = i;
    if (!sources[i].key.empty() && sources[i].status.empty()) {
      auto [it, fresh] = first_with_key.emplace(sources[i].key, i);
      leader[i] = it->second;
      if (!fresh) continue;
    }
    todo.push_back(i);
  }

  std::atomic<size_t> next{0}, finished{0};
  std::atomic<uint64_t> polygons{0};
  auto work = [&] {
    for (size_t t; (t = next.fetch_add(1)) < todo.size();) {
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
      if (!src.status.empty()) {
        f.status = src.status;
        f.error = src.error;
        continue;
      }
      if (src.empty_model) {
        f.format = "none";
        keyframes[i] = make_keyframe(Mesh{}, options);
        continue;
      }
      try {
        std::string bytes = src.read();
        LoadResult loaded = load_mesh(bytes, src.file_name, src.read_sibling, limits);
        bytes = std::string();
        if (!loaded.ok()) {
          f.status = "unreadable";
          f.error = loaded.error;
          continue;
        }
        f.format = loaded.mesh.format;
        Keyframe k = make_keyframe(loaded.mesh, options);
        f.components = uint32_t(k.components.size());
        f.polygons = k.polygons;
        polygons += k.polygons;
        keyframes[i] = std::move(k);
      } catch (const FrameStatus& s) {
        f.status = s.status;
        f.error = s.error;
      } catch (const FatalError&) {
        failures[i] = std::current_exception();
      } catch (const std::bad_alloc&) {
        f.status = "unreadable";
        f.error = "out of memory while loading";
      } catch (const std::exception& e) {
        // One bad version must not stop the history: mark it and go on.
        f.status = "unreadable";
        f.error = e.what();
      }
    }
  };
  unsigned threads =
      std::max(1u, std::min<unsigned>(std::thread::hardware_concurrency(), unsigned(todo.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : failures)
    if (e) std::rethrow_exception(e);

  for (size_t i = 0; i < n; ++i) {
    if (leader[i] != i) {
      FrameInfo copy = frames[leader[i]];
      frames[i] = std::move(copy);
    }
    frames[i].name = sources[i].name;
  }
  report.frames = std::move(frames);
  for (size_t i = 0; i < n; ++i) {
    const std::optional<Keyframe>& k = keyframes[leader[i]];
    if (!k) continue;
    report.analysed.push_back(uint32_t(i));
    report.keyframes.push_back(*k);
  }
}

}  // namespace meshlog
