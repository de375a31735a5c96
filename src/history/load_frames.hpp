// load_frames: model versions (bytes) -> the frames of a Report, each loaded and segmented on its
// own thread. An unreadable version becomes a frame marked unreadable with the loader's message.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/options.hpp"
#include "history/frame_status.hpp"
#include "history/report.hpp"
#include "io/load_mesh.hpp"
#include "util/progress.hpp"

namespace meshlog {

struct FrameSource {
  std::string name;                      // shown to the user
  std::string file_name;                 // its extension picks the reader
  std::function<FrameBytes()> read;      // the bytes or why there are none (an LFS pointer
                                         // without its object); throws FatalError only for
                                         // fatal errors
  std::function<uint64_t()> size;        // how many bytes `read` will give, as far as known
                                         // beforehand (a blob's size); unset: not bounded
  SiblingReader read_sibling;            // files the model refers to, from the same version
  std::string key;                       // sources with equal non-empty keys (a blob id) have
                                         // equal bytes: loaded and segmented once
  // Whether a cached keyframe may stand for this version now; unset: it may. False where
  // reading it would not give that keyframe (an LFS pointer whose object is not in the store
  // now): then it is read, and its status is what reading says.
  std::function<bool()> cacheable;
  FrameStatus status;                    // preset, not ok (deleted): not loaded
  bool empty_model = false;              // /dev/null: a readable model with no parts
};

// Fills report.frames, report.analysed and report.keyframes (not the timeline). progress, when
// given, is told after each version (from the worker threads). `limits` bounds what each version
// may cost (meshlog.maxSize). With a cache, a source with a key (a blob id) whose keyframe is
// there is not read at all (so `limits` does not apply to it); one that is read and loads is
// stored there, unless its model read other files too.
class KeyframeCache;
void load_frames(const std::vector<FrameSource>& sources, const AnalysisOptions& options,
                 Report& report, Progress* progress = nullptr, const ReadLimits& limits = {},
                 KeyframeCache* cache = nullptr);

}  // namespace meshlog
