// select_parts: `--part <selector>` -> the flows it names.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "history/report.hpp"

namespace meshlog {

// selector: a flow id ("12"), a source name ("leg": every flow of that name), or "@x,y,z" (the
// part of the newest analysed version whose centroid is nearest that point).
// Throws FatalError when nothing matches, listing what would.
std::vector<uint32_t> select_parts(const Report& report, const std::string& selector);

// "x,y,z" (spaces allowed after the commas) -> the point; nothing when malformed or not finite.
std::optional<Vec3> parse_point(std::string_view text);

// The part of `frame` whose centroid is nearest `point` (in the file's units; the centroids are
// in the keyframe's, Keyframe::unit_exponent); -1 when the frame has no parts.
int64_t nearest_part(const Keyframe& frame, const Vec3& point);

// "a, b, c" for an error message that lists the names a selector could have used; cut with "…"
// past about 200 characters.
std::string list_names(const std::set<std::string>& names);

// Drops every flow's events but those of `flows` (ascending ids). Flows stay, so ids are stable.
void keep_only_parts(Report& report, const std::vector<uint32_t>& flows);

}  // namespace meshlog
