#include "render/style.hpp"

#include <fmt/format.h>

#include <array>

namespace meshlog {

std::string Style::paint(std::string_view text, std::string_view sgr) const {
  if (!color || text.empty()) return std::string(text);
  return fmt::format("\x1b[{}m{}\x1b[m", sgr, text);
}

// Mid-brightness 256-colour entries that read on dark and light backgrounds, neighbours far
// apart in hue so adjacent ids differ.
static constexpr std::array<int, 18> kFlowPalette = {39,  208, 70,  170, 45,  166, 113, 99,  214,
                                                     37,  204, 142, 63,  173, 35,  135, 178, 31};

std::string Style::flow(std::string_view text, uint32_t flow_id) const {
  return paint(text, fmt::format("38;5;{}", kFlowPalette[flow_id % kFlowPalette.size()]));
}

uint32_t flow_rgb(uint32_t flow_id) {
  // xterm's 6x6x6 cube: entry 16 + 36r + 6g + b, each level one of these.
  static constexpr std::array<uint32_t, 6> kLevel = {0, 95, 135, 175, 215, 255};
  int i = kFlowPalette[flow_id % kFlowPalette.size()] - 16;
  return kLevel[size_t(i / 36)] << 16 | kLevel[size_t(i / 6 % 6)] << 8 | kLevel[size_t(i % 6)];
}

uint32_t op_rgb(Op op) {
  switch (op) {
    case Op::added: return 0x2ec448;  // green
    case Op::deleted: return 0xe0352b;  // red
    case Op::duplicated:
    case Op::instanced:
    case Op::repeated_copy: return 0x2f6fe0;  // blue
    case Op::translated:
    case Op::rotated:
    case Op::model_transformed: return 0x16b8c8;  // cyan
    case Op::polycount_increased:
    case Op::polycount_decreased: return 0xc23fc8;  // magenta
    case Op::size_increased:
    case Op::size_decreased:
    case Op::reshaped: return 0xe8b410;  // yellow
  }
  return 0x808080;
}

std::string Style::op(std::string_view text, Op op) const {
  switch (op) {
    case Op::added: return paint(text, "32");
    case Op::deleted: return paint(text, "31");
    case Op::duplicated:
    case Op::instanced:
    case Op::repeated_copy: return paint(text, "34");
    case Op::translated: return paint(text, "36");
    case Op::polycount_increased:
    case Op::polycount_decreased: return paint(text, "35");
    case Op::size_increased:
    case Op::size_decreased:
    case Op::reshaped: return paint(text, "33");
    case Op::rotated: return paint(text, "36");
    case Op::model_transformed: return paint(text, "1;36");
  }
  return std::string(text);
}

std::string_view op_glyph(Op op) {
  switch (op) {
    case Op::added: return "+";
    case Op::deleted: return "-";
    case Op::duplicated: return "⧉";
    case Op::instanced: return "≡";
    case Op::repeated_copy: return "⋯";
    case Op::translated: return "→";
    case Op::polycount_increased: return "▲";
    case Op::polycount_decreased: return "▼";
    case Op::size_increased: return "⤢";
    case Op::size_decreased: return "⤡";
    case Op::rotated: return "↻";
    case Op::reshaped: return "✎";
    case Op::model_transformed: return "⟲";
  }
  return "?";
}

}  // namespace meshlog
