// engine_id: which keyframe builder this binary is, as a hash of its sources (generated at build
// time by cmake/engine_id.cmake). Two builds with the same id make the same keyframes.
#pragma once

#include <string_view>

namespace meshlog {

std::string_view engine_id();

}  // namespace meshlog
