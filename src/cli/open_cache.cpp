#include "cli/open_cache.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/read_config.hpp"
#include "util/errors.hpp"
#include "util/format_bytes.hpp"

namespace meshlog {

std::unique_ptr<KeyframeCache> open_keyframe_cache(const Repository& repo,
                                                   std::optional<bool> flag) {
  OpenConfig config = open_config(&repo);
  if (std::optional<std::string> on = config_string(config.get(), "meshlog.cache")) {
    int value = 0;
    if (git_config_parse_bool(&value, on->c_str()) != 0)
      throw fatal(fmt::format("bad config value '{}' for 'meshlog.cache': expected a boolean "
                              "such as true or false",
                              *on));
    if (!flag) flag = value != 0;
  }
  uint64_t max_bytes = kDefaultCacheBytes;
  if (std::optional<std::string> size = config_string(config.get(), "meshlog.cacheSize")) {
    std::optional<uint64_t> parsed = parse_bytes(*size);
    if (!parsed || *parsed == 0)
      throw fatal(fmt::format("bad config value '{}' for 'meshlog.cacheSize': expected a size "
                              "such as 512m or 2g",
                              *size));
    max_bytes = *parsed;
  }
  if (flag && !*flag) return nullptr;

  const std::string common = git_repository_commondir(repo.get());
  struct stat st;
  const bool ours = ::stat(common.c_str(), &st) == 0 && st.st_uid == ::geteuid() &&
                    ::access(common.c_str(), W_OK) == 0;
  std::string dir = common;
  if (!dir.empty() && dir.back() != '/') dir += '/';
  return std::make_unique<KeyframeCache>(dir + "meshlog/cache", max_bytes, ours);
}

}  // namespace meshlog
