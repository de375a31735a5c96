#include "cli/configured_read_limits.hpp"

#include <fmt/format.h>

#include "git/command_line_config.hpp"
#include "util/errors.hpp"
#include "util/format_bytes.hpp"

namespace meshlog {

// meshlog.maxSize from `git -c`, else from the config files.
static std::optional<std::string> max_size_setting(const Repository* repo) {
  if (auto given = command_line_config("meshlog.maxSize")) return given;
  Libgit2Session session;
  // Outside a given repository, the one around the current directory (git runs a textconv
  // there), else the user's and the system's config.
  git_repository* found = nullptr;
  if (!repo && git_repository_open_ext(&found, ".", 0, nullptr) < 0) found = nullptr;
  RepositoryHandle around(found);
  git_repository* r = repo ? repo->get() : found;
  git_config* raw = nullptr;
  int rc = r ? git_repository_config_snapshot(&raw, r) : git_config_open_default(&raw);
  if (rc < 0) return std::nullopt;
  ConfigHandle config(raw);
  git_buf buf = GIT_BUF_INIT;
  if (git_config_get_string_buf(&buf, config.get(), "meshlog.maxSize") < 0) return std::nullopt;
  std::string text(buf.ptr, buf.size);
  git_buf_dispose(&buf);
  return text;
}

ReadLimits configured_read_limits(const Repository* repo) {
  std::optional<std::string> setting = max_size_setting(repo);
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
