// Report: what every renderer (text log, JSON) is given — the frames as the user named them, the
// readable ones analysed, and the timeline over those.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/timeline.hpp"
#include "history/frame_status.hpp"
#include "history/scale.hpp"

namespace meshlog {

struct FrameInfo {
  std::string name;            // file name, or `<short commit> <path>` in a repository
  FrameStatus status;          // ok, or what kept it from being read and why
  std::string format;          // the loader's format when ok
  std::string warning;         // when ok, what the reader tolerated (an STL's padding), or empty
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
  bool merge = false;        // the commit is a merge
  bool shallow = false;      // a shallow clone's history is cut at this commit
  // The history graph: the frames this version follows (git's rewritten parents), first parent
  // first; and the frame holding its first parent's version of the file, -1 for none. Without a
  // repository (--no-index) each frame follows the one before it.
  std::vector<uint32_t> parents;
  int32_t base = -1;
  bool base_unread = false;  // the file's history goes on before this one, but was not read (-n)
  // Set by analyze_report: the analysed frame this version's step is computed against — its
  // base, or the base's own base when that version was deleted or unreadable; -1 when there is
  // no step into it (the first version).
  int32_t step_from = -1;
  bool readded = false;  // the step crosses a deletion: the file was added back
  bool context = false;  // read only so the oldest version shown has its step (-n): not shown
};

struct Report {
  std::vector<FrameInfo> frames;
  // analysed[k]: the index in `frames` of keyframes[k]; the timeline's frame numbers are k.
  std::vector<uint32_t> analysed;
  std::vector<Keyframe> keyframes;
  // The keyframe cache's key of each keyframe (parallel to keyframes), empty where it has none:
  // analyze_report keeps the comparisons into that keyframe under it.
  std::vector<std::string> cache_keys;
  Timeline timeline;
  // The model's size, for rounding printed coordinates: the largest keyframe scale, with the
  // keyframes' common unit (analyze_report brings them to one).
  Scale scale() const;
  // Whether pictures stand the model on z rather than y: the one of the planes y = 0 and z = 0
  // its box sits on (on both: the axis it is flatter along); on neither, z for an STL (3D
  // printing's axes, as slicers show them), y for the other formats.
  bool z_up() const;
};

}  // namespace meshlog
