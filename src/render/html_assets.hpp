// The HTML page's own files (src/render/html/: page.html, page.css and the scripts), copied into
// the binary by the build (cmake/embed_files.cmake writes the definition).
#pragma once

#include <string_view>

namespace meshlog {

// The text of src/render/html/<name>; empty for a name that is not there.
std::string_view html_asset(std::string_view name);

}  // namespace meshlog
