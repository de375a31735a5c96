#include "render/render_check.hpp"

#include <fmt/format.h>

#include <vector>

#include "render/format_number.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

namespace {

// "part 3 "leg" at (x, y, z)": as the user would recognise it.
std::string part_label(const Keyframe& good, const SelectedComponent& part, const Scale& scale) {
  std::string label = "part";
  if (part.flow) label += fmt::format(" {}", *part.flow);
  if (!part.name.empty()) label += fmt::format(" \"{}\"", escape_text(part.name));
  return label + " at " + format_vec(good.components[part.component].centroid, scale);
}

// How the part changed beyond the allowances (check_part), in the log's words; empty when it did
// not.
std::string describe_change(const PartCheck& check, const Scale& scale) {
  if (!check.now) return "missing";
  std::vector<std::string> how;
  if (check.polycount_changed)
    how.push_back(fmt::format("polycount {} → {}", format_count(check.polygons_before),
                              format_count(check.polygons_after)));
  const PartComparison& cmp = check.comparison;
  if (cmp.identical) return check.polycount_changed ? how.front() : std::string();
  if (check.moved) how.push_back("moved by " + format_vec(cmp.translation, scale));
  if (cmp.degrees > 0) how.push_back(fmt::format("turned {:.3g}°", cmp.degrees));
  if (!cmp.same_shape) {
    how.push_back(
        check.resized
            ? fmt::format("resized, box {} → {}", format_vec(cmp.size_before, scale),
                          format_vec(cmp.size_after, scale))
            : fmt::format("reshaped, surface off by up to {}", format_length(cmp.distance, scale)));
  }
  std::string out;
  for (const std::string& h : how) out += (out.empty() ? "" : ", ") + h;
  return out;
}

}  // namespace

std::string render_check_line(const Keyframe& good, const SelectedComponent& part,
                              const PartCheck& check, const std::string& tested) {
  const Scale scale(good.scale, good.unit_exponent);
  const std::string label = part_label(good, part, scale);
  if (!check.changed()) return fmt::format("ok: {} unchanged in {}\n", label, tested);
  return fmt::format("bad: {} {} in {}\n", label, describe_change(check, scale), tested);
}

}  // namespace meshlog
