// render_blame: `git meshlog blame` — for every part of the newest analysed version, the commit
// that added it (through its flow) and the commit that last changed it (blame_parts), as text or
// JSON.
#pragma once

#include <string>
#include <vector>

#include "history/blame_parts.hpp"
#include "history/report.hpp"
#include "render/style.hpp"

namespace meshlog {

// One line per part, newline-terminated:
//   part 12 "leg"  added 1a2b3c4 (Alice, 2024-03-01)  last changed 5d6e7f8 (Bob, 2024-03-04) moved
// Part labels are padded to one column; a copy says "as a duplicate of part K" after its commit;
// a part not changed after it was added says "never changed".
std::string render_blame(const Report& report, const std::vector<BlamedPart>& parts,
                         const Style& style);

// {"schema": "git-meshlog-blame/1", "path": …, "commit": <newest version's commit>,
//  "parts": [{"id": K, "name": "<source name>" | null, "group": G,
//             "added": {"commit", "short", "author", "date", "subject", "op", "template"},
//             "last_changed": {"commit", "short", "author", "date", "subject", "ops": [...]}
//                             | null}, …]}
// with one newline at the end. "template" is a flow id or null; ops use the log's JSON names.
std::string render_blame_json(const Report& report, const std::vector<BlamedPart>& parts);

}  // namespace meshlog
