// edit_distance: Levenshtein distance, for "did you mean …?" suggestions.
#pragma once

#include <string_view>

namespace meshlog {

// Insertions, deletions and substitutions between a and b; stops counting at `limit` (returns
// limit + 1 when the distance is larger), so a long word costs little.
size_t edit_distance(std::string_view a, std::string_view b, size_t limit = 3);

}  // namespace meshlog
