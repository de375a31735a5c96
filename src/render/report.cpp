#include "render/report.hpp"

#include <algorithm>

namespace meshlog {

Scale Report::scale() const {
  Scale s;
  for (const Keyframe& k : keyframes)
    if (k.scale > s.size) s = Scale(k.scale, k.unit_exponent);
  return s;
}

}  // namespace meshlog
