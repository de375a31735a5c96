#include "cli/run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>

#include "cli/command.hpp"
#include "history/disk_keyframe.hpp"
#include "render/format_number.hpp"
#include "render/render_summary.hpp"
#include "util/errors.hpp"
#include "util/escape_text.hpp"

namespace meshlog {

static constexpr Option kOptions[] = {kShortHelpOption, kHelpOption};
const std::span<const Option> kSummaryOptions = kOptions;

// What tells two unreadable versions apart in `git diff`'s text: the size and git's blob id of
// the bytes ("1,204 bytes, blob 3b18e51…").
static std::string identify(const DiskKeyframe& version) {
  return fmt::format("{} bytes, blob {}", format_count(version.size), version.blob_id);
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

  std::string out;
  const DiskKeyframe version = disk_keyframe(path, inv.read_limits());
  if (!version.status.ok()) {
    out =
        fmt::format("{}: {}\n", to_string(version.status.kind), escape_text(version.status.reason));
  } else {
    // stderr reaches the user of `git diff` too; stdout is the text git compares.
    if (!version.warning.empty())
      std::fprintf(stderr, "warning: %s\n", escape_text(version.warning).c_str());
    if (!version.error.empty()) {
      out = fmt::format("unreadable: {}: {}\n", identify(version), escape_text(version.error));
    } else {
      out = render_summary(version.keyframe, version.format);
    }
  }
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

}  // namespace meshlog
