#include "cli/run_summary.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "analysis/make_keyframe.hpp"
#include "cli/load_frames.hpp"
#include "cli/read_history.hpp"
#include "io/load_mesh.hpp"
#include "render/render_summary.hpp"
#include "util/errors.hpp"

namespace meshlog {

// Larger files are summarised as unreadable rather than read, like --no-index does: no model in a
// repository is this big, and reading it would be an allocation sized by the input.
static constexpr uintmax_t kMaxFileBytes = uintmax_t(4) << 30;

static FatalError summary_usage(const std::string& message) {
  return FatalError(fmt::format("error: {}\n\n{}", message, kSummaryUsage), kExitUsage);
}

int run_summary(const std::vector<std::string>& args) {
  // Accepted: `-h`/`--help`; `--` ends the options (for a file named like one); one file.
  std::vector<std::string> files;
  bool options_done = false;
  for (const std::string& a : args) {
    if (!options_done && a == "--") {
      options_done = true;
    } else if (!options_done && (a == "-h" || a == "--help")) {
      std::fputs(kSummaryUsage, stdout);
      return 0;
    } else if (!options_done && a.size() > 1 && a[0] == '-') {
      throw summary_usage(fmt::format("unknown option '{}'", a));
    } else {
      files.push_back(a);
    }
  }
  if (files.size() != 1)
    throw summary_usage(files.empty() ? "no file given" : "expected exactly one file");
  const std::string& path = files[0];

  std::error_code ec;
  auto st = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(st))
    throw fatal(fmt::format("cannot read '{}': No such file or directory", path));
  if (std::filesystem::is_directory(st)) throw fatal(fmt::format("'{}' is a directory", path));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fatal(fmt::format("cannot read '{}': {}", path, std::strerror(errno)));

  std::string out;
  uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxFileBytes) {
    out = fmt::format("unreadable: {} bytes, over the 4 GiB limit\n", size);
  } else {
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      // Without git-lfs's filter configured, git hands us a blob stored in LFS as its pointer:
      // the object comes from the store of the repository we are run in.
      if (parse_lfs_pointer(bytes)) bytes = resolve_lfs(std::move(bytes), lfs_store_here(), false);
      // git hands a textconv driver a temporary file that keeps the extension, so the name picks
      // the reader.
      LoadResult loaded = load_mesh(bytes, path);
      bytes = std::string();
      if (!loaded.ok()) {
        out = fmt::format("unreadable: {}\n", loaded.error);
      } else {
        out = render_summary(make_keyframe(loaded.mesh), loaded.mesh.format);
      }
    } catch (const FrameStatus& s) {
      out = fmt::format("{}: {}\n", s.status, s.error);
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
