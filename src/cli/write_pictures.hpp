// write_pictures: --html and --png, the report as pictures instead of text.
#pragma once

#include <optional>
#include <string>

#include "history/report.hpp"

namespace meshlog {

struct PictureRequest {
  std::optional<std::string> html;  // --html[=<file>]: the page's file, "" for stdout
  std::string png_dir;              // --png <dir>, empty for none
  std::string title;                // heads the page: the model's path
  bool diff = false;                // two versions: the page offers side by side
  bool compress = true;             // the timeline's rows as --timeline shows them
  std::optional<bool> z_up;         // --up; unset: Report::z_up
};

// Writes what `request` asks for: the page to its file (or appended to `out`, for stdout), one
// PNG per step into the folder (made when missing), each file written named on a line of `out`.
// Returns whether anything was asked for. Throws FatalError when a file cannot be written, or
// for the page on a terminal.
bool write_pictures(const Report& report, const PictureRequest& request, std::string& out);

}  // namespace meshlog
