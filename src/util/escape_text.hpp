// escape_text: bytes from a file made safe to print on a terminal.
#pragma once

#include <string>
#include <string_view>

namespace meshlog {

// Returns `text` with every byte that could drive a terminal written out as an escape: the C0
// controls and DEL as \t, \n, \r or \xNN (ESC is \x1b), C1 controls (U+0080..U+009F) as \u0080..,
// and bytes that are not valid UTF-8 as \xNN (a lone 0x9b is a CSI to some terminals). Valid
// UTF-8 text otherwise passes unchanged, so names in any script still read. For every byte that
// comes from a file (part names, quoted bytes in errors, paths) in every text output; JSON has
// escapes of its own.
std::string escape_text(std::string_view text);

}  // namespace meshlog
