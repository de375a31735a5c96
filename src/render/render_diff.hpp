// render_diff: `git meshlog diff` as text — the two versions' part and polygon counts, then the
// operations of the step between them in the log's words.
#pragma once

#include <string>

#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

struct DiffText {
  std::string text;
  // Whether any part changed (--exit-code); true also when no step could be computed (an
  // unreadable side), since git calls an external diff only for files that differ.
  bool changed = true;
};

// The operations of the step into the second analysed frame, one line each ("    "-indented,
// newline-terminated), grouped by part; "    no part changed" when there is none.
// Precondition: the report has two keyframes and is analysed (analyze_report).
DiffText render_step(const Report& report, const Style& style);

struct DiffSides {
  // git's external-diff call: a `diff --meshlog a/<path> b/<new_path>` header names the file, as
  // git's own diff does, and the frames' names are not repeated.
  bool external = false;
  std::string path, new_path;
  bool added = false;    // the old side is /dev/null
  bool deleted = false;  // the new side is /dev/null
};

// The whole text: the header (external), then each unreadable side's status and reason, or the
// counts ("new file: …", "deleted file: …", "parts a → b, polygons c → d") and render_step.
// report: the two sides' frames, analysed when both are readable.
DiffText render_diff(const Report& report, const DiffSides& sides, const Style& style);

}  // namespace meshlog
