// run_diff: `git meshlog diff <old> <new>` — the part operations between two versions of a model,
// in the log's words; also git's external-diff (diff.external, GIT_EXTERNAL_DIFF) and difftool
// calling conventions.
#pragma once

#include <span>

#include "cli/invocation.hpp"
#include "cli/read_args.hpp"

namespace meshlog {

inline constexpr const char* kDiffUsage =
    "usage: git meshlog diff [<options>] <old> <new>\n"
    "   or: git meshlog diff [<options>] <path> <old-file> <old-hex> <old-mode> <new-file> "
    "<new-hex> <new-mode>\n"
    "\n"
    "    <old>, <new>          a model file, or <rev>:<path> (path from the top of the tree;\n"
    "                          ./ or ../ from the current directory); a file on disk wins\n"
    "    the 7-argument form is git's external-diff call (/dev/null for an added or deleted\n"
    "    file): git config diff.external 'git-meshlog diff'\n"
    "    as a difftool: git config difftool.meshlog.cmd 'git-meshlog diff \"$LOCAL\" \"$REMOTE\"'\n"
    "    /dev/null is a model with no parts; an unreadable side is reported, exit 0\n"
    "\n"
    "    --format=<fmt>        text (default) or json (the git-meshlog/1 document, two frames)\n"
    "    --color[=<when>]      colour: always, never or auto (default); --no-color\n"
    "    --html[=<file>]       the two versions as an HTML page (3D view, overlay or side by\n"
    "                          side), to <file> or stdout; as a difftool: git difftool -t\n"
    "                          meshlog-html (git meshlog setup)\n"
    "    --exit-code           exit 1 when any part changed, 0 otherwise; --no-exit-code\n"
    "    --lfs-fetch           fetch the Git LFS objects missing for <rev>:<path> versions\n"
    "                          first (with `git lfs fetch`); also meshlog.lfsFetch\n"
    "    --no-pager            do not pipe the text into a pager (--paginate: do)\n"
    "    -h                    this help\n";

extern const std::span<const Option> kDiffOptions;  // for read_args and the completions

// The words after "diff" (invocation.args()). Prints on stdout, the text through the pager as the
// log does; returns the exit code: 0, or with --exit-code 1 when any part changed. Throws
// FatalError 129 for bad usage, 128 for a missing file, a bad revision or (in the two-argument
// form) a version that is not a readable model. In the external-diff form an unreadable version
// is reported on stdout and the exit code stays 0, so that git goes on with the other files.
int run_diff(Invocation& invocation);

}  // namespace meshlog
