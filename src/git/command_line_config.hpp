// command_line_config: the settings of `git -c key=value`, which git hands to the commands it runs
// in the environment and libgit2 does not read.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace meshlog {

// Parses GIT_CONFIG_PARAMETERS as git writes it: shell-single-quoted entries separated by
// spaces, each 'key=value' (git before 2.31) or 'key'='value', a quote inside written as '\''; a
// key with no value means true. Returns nothing when the text is malformed (git itself stops
// then). Keys are lowercased (none of ours has a subsection).
std::optional<std::vector<std::pair<std::string, std::string>>> parse_config_parameters(
    std::string_view text);

// The value of `key` ("meshlog.alpha", any case) given on the command line: the last one of
// GIT_CONFIG_PARAMETERS, then of GIT_CONFIG_COUNT with GIT_CONFIG_KEY_<n>/GIT_CONFIG_VALUE_<n>
// (`git --config-env`), which win over every config file, as in git.
std::optional<std::string> command_line_config(std::string_view key);

}  // namespace meshlog
