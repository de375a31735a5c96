// Style: terminal colours, or none. Passed explicitly to every renderer (no global state).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "analysis/timeline.hpp"

namespace meshlog {

struct Style {
  bool color = false;

  // `text` wrapped in an SGR sequence (e.g. "1;32") when colour is on.
  std::string paint(std::string_view text, std::string_view sgr) const;
  // A 256-colour foreground that stays the same for a flow id across commits and runs.
  std::string flow(std::string_view text, uint32_t flow_id) const;
  // The colour of an operation kind: green for additions, red for deletions, ...
  std::string op(std::string_view text, Op op) const;
  std::string dim(std::string_view text) const { return paint(text, "2"); }
  std::string bold(std::string_view text) const { return paint(text, "1"); }
};

// The same colours as 0xRRGGBB for pictures (the HTML page, the PNGs): a flow's 256-colour entry
// as xterm draws it, and an operation's colour in the hue its terminal colour names.
uint32_t flow_rgb(uint32_t flow_id);
uint32_t op_rgb(Op op);

// The glyph printed before an operation in the log: "+" added, "-" deleted, ...
std::string_view op_glyph(Op op);

}  // namespace meshlog
