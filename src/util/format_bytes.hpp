// format_bytes / parse_bytes: sizes as people write them in messages and in git config.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace meshlog {

// 2147483648 -> "2 GiB", 536870912 -> "512 MiB", 1536 -> "1.5 KiB", 100 -> "100 bytes".
std::string format_bytes(uint64_t bytes);

// A size in git config's spelling: digits with an optional k, m or g suffix (any case, powers of
// 1024), as `git config --type=int` reads it. Nothing when it is not one or overflows.
std::optional<uint64_t> parse_bytes(std::string_view text);

}  // namespace meshlog
