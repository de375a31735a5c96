// Report: what every renderer (text log, JSON) is given — the frames as the user named them, the
// readable ones analysed, and the timeline over those.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/timeline.hpp"

namespace meshlog {

struct FrameInfo {
  std::string name;            // file name, or `<short commit> <path>` in a repository
  std::string status = "ok";   // "ok", "unreadable", "lfs-pointer"
  std::string error;           // why it is not "ok"
  std::string format;          // the loader's format when ok
  uint32_t components = 0;
  uint64_t polygons = 0;

  // In a repository (all empty for --no-index): the commit this version is from.
  std::string commit;        // full id
  std::string short_id;
  std::string blob;          // full id; empty when the commit deleted the file
  std::string path;          // the file's path at this commit
  std::string renamed_from;  // set when this commit renamed the file
  std::string author;        // "Name <email>"
  std::string date;          // ISO 8601 with the author's offset
  std::string subject;
  bool deleted = false;      // the commit removed the file: this ends a segment
  bool segment_start = false;  // the first version after a deletion: a new segment starts
  bool context = false;  // read only so the oldest version shown has its step (-n): not shown
};

struct Report {
  std::vector<FrameInfo> frames;
  // analysed[k]: the index in `frames` of keyframes[k]; the timeline's frame numbers are k.
  std::vector<uint32_t> analysed;
  std::vector<Keyframe> keyframes;
  Timeline timeline;
  // The model's size, for rounding printed coordinates: the largest keyframe scale.
  double scale() const;
};

}  // namespace meshlog
