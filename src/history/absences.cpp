#include "history/absences.hpp"

#include <algorithm>

namespace meshlog {

std::vector<Absence> absences(const Timeline& timeline, const std::vector<int32_t>& step_from) {
  std::vector<Absence> out;
  auto previous = [&](int64_t k) -> int64_t {
    return step_from.empty() ? k - 1 : step_from[size_t(k)];
  };
  for (const Flow& flow : timeline.flows) {
    std::vector<uint32_t> present;  // the flow's frames, ascending
    for (const auto& [frame, component] : flow.components) present.push_back(frame);
    auto in_flow = [&](int64_t k) {
      return std::binary_search(present.begin(), present.end(), uint32_t(k));
    };
    for (size_t i = 1; i < present.size(); ++i) {
      // Back along the steps into this frame to the last version that had the part.
      int64_t first_without = -1, at = previous(present[i]);
      uint32_t without = 0;
      for (; at >= 0 && !in_flow(at); at = previous(at), ++without) first_without = at;
      if (at >= 0 && without > 0)
        out.push_back({flow.id, uint32_t(first_without), present[i], without});
    }
  }
  return out;
}

}  // namespace meshlog
