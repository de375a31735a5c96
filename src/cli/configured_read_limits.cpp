#include "cli/configured_read_limits.hpp"

#include <fmt/format.h>

#include "util/errors.hpp"
#include "util/format_bytes.hpp"

namespace meshlog {

ReadLimits configured_read_limits(const Config& config) {
  if (!config.max_size) return ReadLimits{};
  const std::string& text = *config.max_size;
  std::optional<uint64_t> size = parse_bytes(text);
  if (!size || *size == 0)
    throw fatal(
        fmt::format("bad config value '{}' for 'meshlog.maxSize': expected a size such "
                    "as 1g or 800m",
                    text));
  return read_limits_for_max_size(*size);
}

}  // namespace meshlog
