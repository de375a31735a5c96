// render_json: a Report as the `git-meshlog/1` JSON document (the contract in the README).
#pragma once

#include <string>

#include "history/report.hpp"

namespace meshlog {

// One JSON document, newline-terminated. Frame numbers in flows and events are indices into
// report.frames (unreadable frames keep their index and appear in no flow).
std::string render_json(const Report& report);

}  // namespace meshlog
