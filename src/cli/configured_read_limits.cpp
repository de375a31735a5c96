#include "cli/configured_read_limits.hpp"

#include <fmt/format.h>

#include "cli/read_config.hpp"
#include "util/errors.hpp"
#include "util/format_bytes.hpp"

namespace meshlog {

ReadLimits configured_read_limits(const Repository* repo) {
  // `git -c` first, then the config files (read_config).
  std::optional<std::string> setting = config_string(open_config(repo).get(), "meshlog.maxSize");
  if (!setting) return ReadLimits{};
  const std::string& text = *setting;
  std::optional<uint64_t> size = parse_bytes(text);
  if (!size || *size == 0)
    throw fatal(
        fmt::format("bad config value '{}' for 'meshlog.maxSize': expected a size such "
                    "as 1g or 800m",
                    text));
  return read_limits_for_max_size(*size);
}

}  // namespace meshlog
