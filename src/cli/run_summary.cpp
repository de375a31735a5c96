#include "cli/run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "analysis/make_keyframe.hpp"
#include "cli/command.hpp"
#include "git/blob_id.hpp"
#include "history/disk_source.hpp"
#include "history/read_disk_file.hpp"
#include "io/load_mesh.hpp"
#include "render/format_number.hpp"
#include "render/render_summary.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

static constexpr Option kOptions[] = {kShortHelpOption, kHelpOption};
const std::span<const Option> kSummaryOptions = kOptions;

// What tells two unreadable versions apart in `git diff`'s text: the size and git's blob id of
// the bytes ("1,204 bytes, blob 3b18e51…"). An LFS pointer whose object is missing says its oid.
static std::string identify(std::string_view bytes) {
  return fmt::format("{} bytes, blob {}", format_count(bytes.size()), blob_id(bytes));
}

int run_summary(Invocation& inv) {
  // Accepted: `-h`/`--help`; `--` ends the options (for a file named like one); one file.
  std::vector<std::string> files;
  ArgReader reader(inv.args(), kSummaryOptions);
  while (std::optional<Arg> a = reader.next()) {
    if (a->option) {  // -h or --help
      std::fputs(kSummaryUsage, stdout);
      return 0;
    }
    files.emplace_back(a->operand);
  }
  if (files.size() != 1)
    throw usage_error(files.empty() ? "no file given" : "expected exactly one file");
  const std::string& path = files[0];

  ReadLimits limits = inv.read_limits();
  std::string out;
  // Without git-lfs's filter configured, git hands us a blob stored in LFS as its pointer:
  // the object comes from the store of the repository we are run in.
  FrameBytes read = read_disk_model(path, limits);
  if (!read.status.ok()) {
    out = fmt::format("{}: {}\n", to_string(read.status.kind), escape_text(read.status.reason));
  } else {
    // git hands a textconv driver a temporary file that keeps the extension, so the name picks
    // the reader.
    LoadResult loaded = load_mesh(read.bytes, path, disk_siblings(path, limits), limits);
    // stderr reaches the user of `git diff` too; stdout is the text git compares.
    if (!loaded.warning.empty())
      std::fprintf(stderr, "warning: %s\n", escape_text(loaded.warning).c_str());
    if (!loaded.ok()) {
      out = fmt::format("unreadable: {}: {}\n", identify(read.bytes), escape_text(loaded.error));
    } else {
      out = render_summary(make_keyframe(loaded.mesh), loaded.mesh.format);
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
