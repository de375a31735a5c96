#include "cli/run_no_index.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli/analyze_report.hpp"
#include "cli/load_frames.hpp"
#include "cli/progress.hpp"
#include "render/render_json.hpp"
#include "render/render_log.hpp"
#include "render/render_timeline.hpp"
#include "util/errors.hpp"

namespace meshlog {

// Larger files are marked unreadable rather than read: no model in a repository is this big, and
// reading it would be an allocation sized by the input.
static constexpr uintmax_t kMaxFileBytes = uintmax_t(4) << 30;

static std::string read_file(const std::string& path) {
  std::error_code ec;
  uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    throw std::runtime_error(fmt::format("{} bytes, over the 4 GiB limit", size));
  }
  std::ifstream in(path, std::ios::binary);
  std::string bytes;
  bytes.resize(ec ? 0 : size);
  in.read(bytes.data(), std::streamsize(bytes.size()));
  bytes.resize(size_t(in.gcount()));
  return bytes;
}

int run_no_index(const Command& cmd) {
  std::vector<FrameSource> sources;
  for (const std::string& path : cmd.files) {
    // A missing or unreadable path is the user's typo, not a damaged keyframe: stop, like git.
    std::error_code ec;
    auto st = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(st))
      throw fatal(fmt::format("cannot read '{}': No such file or directory", path));
    if (std::filesystem::is_directory(st)) throw fatal(fmt::format("'{}' is a directory", path));
    if (access(path.c_str(), R_OK) != 0)
      throw fatal(fmt::format("cannot read '{}': {}", path, std::strerror(errno)));
    FrameSource src;
    src.name = path;
    src.file_name = path;
    src.read = [path] { return read_file(path); };
    sources.push_back(std::move(src));
  }
  Report report;
  {
    Progress progress(progress_wanted(cmd.quiet), "Reading keyframes");
    load_frames(sources, cmd.analysis, report, &progress);
  }
  analyze_report(report, cmd.analysis);

  Style style{use_color(cmd.color)};
  std::string out;
  if (cmd.format == OutputFormat::json) {
    out = render_json(report);
  } else if (cmd.view == LogView::timeline) {
    out = render_timeline(report, {cmd.compress.value_or(true), terminal_width()}, style);
  } else if (cmd.compress.value_or(false)) {
    out = render_compressed_log(report, style);
  } else {
    out = render_log(report, style);
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
