// read_disk_file: the bytes of a model file named on the command line, read only when it is a
// regular file within the size limit.
#pragma once

#include <string>

#include "history/frame_status.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

// Opens without blocking (a FIFO must not hang the run) and checks the opened file itself:
//   - missing, not readable, a directory, or not a regular file (/dev/zero, a FIFO, a socket):
//     throws FatalError at once ("fatal: cannot read '/dev/zero': not a regular file (a
//     character device)"), since the path is the user's mistake, not a damaged version;
//   - larger than limits.max_bytes: returns the status unreadable with size_limit_error(...),
//     so that the frame says which limit and how to raise it.
// Otherwise returns exactly the bytes that fstat(2) reported: a big file mapped (util/mapped_file),
// whose reader checks Bytes::damaged once it has read them.
FrameBytes read_disk_file(const std::string& path, const ReadLimits& limits);

// The checks of read_disk_file that come before reading, for commands that check every path
// before they start: throws the same FatalErrors; returns the file's size.
uint64_t require_regular_file(const std::string& path);

// Serves the files a model on disk refers to (`.gltf` -> `.bin`) from the model's own folder and
// its subfolders, never outside it: a path that resolves (symlinks followed) outside the folder,
// or that is not a regular file within limits.max_bytes, does not exist.
SiblingReader disk_siblings(const std::string& model_path, const ReadLimits& limits);

}  // namespace meshlog
