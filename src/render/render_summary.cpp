#include "render/render_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "render/format_number.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

std::string render_summary(const Keyframe& keyframe, const std::string& format) {
  const Scale scale(keyframe.scale, keyframe.unit_exponent);
  std::string out;
  out += fmt::format("format {}\n", format);
  out += fmt::format("parts {}\n", format_count(keyframe.components.size()));
  out += fmt::format("polygons {}\n", format_count(keyframe.polygons));
  if (keyframe.components.empty()) {
    out += "bounding box none\n";
    return out;
  }
  out += fmt::format("bounding box {} to {}\n", format_vec(keyframe.bbox_min, scale),
                     format_vec(keyframe.bbox_max, scale));

  std::vector<std::string> lines;
  lines.reserve(keyframe.components.size());
  for (uint32_t i = 0; i < keyframe.components.size(); ++i) {
    const Component& c = keyframe.components[i];
    const std::string* name = keyframe.name_of(i);
    // Unnamed parts are not labelled by their self-similarity group: groups are numbered in file
    // order, so adding one part early in the file would renumber, and change the line of, every
    // unnamed part after it. Quoting names keeps a part named "unnamed" apart.
    std::string label =
        name ? fmt::format("part \"{}\"", escape_text(*name)) : std::string("part unnamed");
    // The box a user measures: axis-aligned, in the file's axes (the log's size events print the
    // same one), not the tilted PCA box.
    const Vec3 size = c.bounds_max - c.bounds_min;
    lines.push_back(fmt::format("{}: {} polygon{}, centroid {}, box {} × {} × {}", label,
                                format_count(c.polygons), c.polygons == 1 ? "" : "s",
                                format_vec(c.centroid, scale), format_length(size.x(), scale),
                                format_length(size.y(), scale), format_length(size.z(), scale)));
  }
  // Sorting by the printed text (not by file order) is what makes the output stable: reordering
  // the file, or re-exporting it, moves no line.
  std::sort(lines.begin(), lines.end());
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace meshlog
