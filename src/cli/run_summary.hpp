// run_summary: `git meshlog summary <file>` — a model as stable text, for git's textconv
// (`diff.mesh.textconv = git-meshlog summary`), so `git diff` shows which parts changed.
#pragma once

#include <span>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

inline constexpr const char* kSummaryUsage =
    "usage: git meshlog summary <file>\n"
    "\n"
    "    prints a model as stable, line-oriented text: format, parts, polygons and bounding box,\n"
    "    then one line per part, sorted; use it as a textconv driver:\n"
    "        git config diff.mesh.textconv 'git-meshlog summary'\n"
    "        echo '*.obj diff=mesh' >> .gitattributes\n"
    "    a file that exists but cannot be read as a model prints 'unreadable: <size>, blob <id>:\n"
    "    <why>', exit 0; only regular files are read, within meshlog.maxSize (512m); a Git LFS\n"
    "    pointer is read from the local LFS store of the repository it is run in, or prints\n"
    "    'lfs-pointer: <why>' when its object is not there\n"
    "\n"
    "    -h                    this help\n";

extern const std::span<const Option> kSummaryOptions;  // for read_args and the completions

// The words after "summary" (invocation.args()). Prints on stdout; returns the exit code: 0, also
// when the file is not a readable model (it prints "unreadable: <message>" as its summary, because
// git aborts the whole diff when a textconv driver fails). Throws FatalError 129 for bad usage and
// 128 when the file does not exist or is not a regular file (a typo, not a version git handed us).
int run_summary(Invocation& invocation);

}  // namespace meshlog
