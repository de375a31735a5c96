// base64: bytes as RFC 4648 text and back, for binary records kept in git notes (which git shows
// and merges as text).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace meshlog {

// Standard alphabet with '=' padding, in lines of 76 characters each ended by '\n'.
std::string base64_encode(std::string_view bytes);

// The inverse; line breaks (\n, \r\n) are skipped. Nothing for any other character outside the
// alphabet, misplaced padding or a length that is not whole.
std::optional<std::string> base64_decode(std::string_view text);

}  // namespace meshlog
