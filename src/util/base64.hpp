// base64: bytes as RFC 4648 base64 text (with padding), for binary data inside a text document.
#pragma once

#include <string>
#include <string_view>

namespace meshlog {

std::string base64(std::string_view bytes);

}  // namespace meshlog
