// render_check: the lines `git meshlog check` prints, one per part it watches — whether the part
// of the known-good version is still there, unchanged, in the version under test, in the log's
// words.
#pragma once

#include <string>

#include "analysis/keyframe.hpp"
#include "history/check_part.hpp"
#include "history/select_components.hpp"

namespace meshlog {

// good: the known-good keyframe; part: one of its parts (select_components); check: that part
// against the version under test (check_part); tested: the name of that version (a short commit
// id). One newline-terminated line:
//   ok: part 3 "leg" at (0.9, 0.4, 0.5) unchanged in 1a2b3c4
//   bad: part "leg" at (0.9, 0.4, 0.5) moved by (0, 0, 0.3), turned 12° in 1a2b3c4
//   bad: part at (0.9, 0.4, 0.5) missing in 1a2b3c4
// "bad" exactly when check.changed(). The flow id is there when the selector was one; lengths
// are rounded to the known-good model's size (format_number).
std::string render_check_line(const Keyframe& good, const SelectedComponent& part,
                              const PartCheck& check, const std::string& tested);

}  // namespace meshlog
