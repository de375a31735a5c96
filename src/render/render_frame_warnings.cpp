#include "render/render_frame_warnings.hpp"

#include <fmt/format.h>

#include "util/escape_text.hpp"

namespace meshlog {

std::string render_frame_warnings(const Report& report) {
  std::string out;
  for (const FrameInfo& f : report.frames)
    if (!f.warning.empty() && !f.context)
      out += fmt::format("warning: {}: {}\n", escape_text(f.name), escape_text(f.warning));
  return out;
}

}  // namespace meshlog
