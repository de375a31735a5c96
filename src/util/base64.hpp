// base64: bytes as RFC 4648 text (standard alphabet, '=' padding) and back, for binary data
// inside a text document: geometry in an HTML page, keyframe cache entries in git notes (which
// git shows and merges as text).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace meshlog {

// One line, no line break.
std::string base64(std::string_view bytes);

// In lines of 76 characters, each ended by '\n' (as MIME writes it).
std::string base64_lines(std::string_view bytes);

// The inverse of both; line breaks (\n, \r\n) are skipped. Nothing for any other character
// outside the alphabet, misplaced padding or a length that is not whole.
std::optional<std::string> base64_decode(std::string_view text);

}  // namespace meshlog
