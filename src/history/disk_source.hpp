// disk_source: versions of the model that are files on disk (a `diff` operand, git's temporary
// copy of a blob for an external diff or a textconv), and /dev/null as a model with no parts.
#pragma once

#include <string>

#include "history/frame_status.hpp"
#include "history/load_frames.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// The bytes of a file on disk (read_disk_file, with its FatalErrors). A Git LFS pointer (git's
// temporary copy of a blob in an external diff, or a work tree file never smudged) stands for
// its object in the store of the repository we are in (lfs_store_here, resolve_lfs without
// offering --lfs-fetch).
FrameBytes read_disk_model(const std::string& path, const ReadLimits& limits);

// The file at `path` (read_disk_model) as a source named `name`; `file_name`'s extension picks
// the reader, and the files the model refers to come from its folder (disk_siblings). `limits`
// must outlive the source.
FrameSource disk_source(const std::string& name, const std::string& path,
                        const std::string& file_name, const ReadLimits& limits);

// /dev/null, git's name for the missing side of an added or deleted file: a model with no parts,
// so that every part shows as added or deleted.
FrameSource empty_source(const std::string& name);

}  // namespace meshlog
