// load_frames: model versions (bytes) -> the frames of a Report, each loaded and segmented on its
// own thread. An unreadable version becomes a frame marked unreadable with the loader's message.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "analysis/options.hpp"
#include "cli/progress.hpp"
#include "io/load_mesh.hpp"
#include "render/frame_status.hpp"
#include "render/report.hpp"

namespace meshlog {

struct FrameSource {
  std::string name;                      // shown to the user
  std::string file_name;                 // its extension picks the reader
  std::function<FrameBytes()> read;      // the bytes or why there are none (an LFS pointer
                                         // without its object); throws FatalError only for
                                         // fatal errors
  SiblingReader read_sibling;            // files the model refers to, from the same version
  std::string key;                       // sources with equal non-empty keys (a blob id) have
                                         // equal bytes: loaded and segmented once
  FrameStatus status;                    // preset, not ok (deleted): not loaded
  bool empty_model = false;              // /dev/null: a readable model with no parts
};

// `-v`: one `warning: <frame>: <what was tolerated>` line on stderr for each version whose reader
// tolerated something (Report's FrameInfo::warning), bytes from files escaped.
void print_frame_warnings(const Report& report);

// Fills report.frames, report.analysed and report.keyframes (not the timeline). progress, when
// given, is told after each version (from the worker threads). `limits` bounds
// what each version may cost (meshlog.maxSize).
void load_frames(const std::vector<FrameSource>& sources, const AnalysisOptions& options,
                 Report& report, Progress* progress = nullptr, const ReadLimits& limits = {});

}  // namespace meshlog
