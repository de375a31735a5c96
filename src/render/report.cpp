#include "render/report.hpp"

#include <algorithm>

namespace meshlog {

double Report::scale() const {
  double s = 0;
  for (const Keyframe& k : keyframes) s = std::max(s, k.scale);
  return s;
}

}  // namespace meshlog
