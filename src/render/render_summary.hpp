// render_summary: one model version as stable, line-oriented text — what `git meshlog summary`
// prints as a textconv driver, so that `git diff` on a model shows which parts changed.
#pragma once

#include <string>

#include "analysis/keyframe.hpp"

namespace meshlog {

// keyframe: the version, split into parts (make_keyframe). format: the loader's format name
// ("obj", "stl", ...), printed in the header.
//
// Returns newline-terminated lines: a header (format, parts, polygons, bounding box), then one
// line per part (its quoted source name, or `unnamed`; polygon count; centroid; PCA box extents,
// largest first). Lengths are rounded to a ten-thousandth of the model size
// (format_length), so float noise does not show. Part lines are sorted by their own text, so an
// unchanged part prints an unchanged line wherever it sits in the file.
std::string render_summary(const Keyframe& keyframe, const std::string& format);

}  // namespace meshlog
