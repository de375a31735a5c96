// disk_keyframe: one model file on disk read, loaded and split into parts — the version `git
// meshlog summary` prints for git's textconv, which hands it a temporary copy of a blob.
#pragma once

#include <cstdint>
#include <string>

#include "analysis/keyframe.hpp"
#include "history/frame_status.hpp"
#include "io/load_mesh.hpp"

namespace meshlog {

struct DiskKeyframe {
  FrameStatus status;   // of reading the bytes (read_disk_model); when not ok, nothing below is
                        // set
  std::string warning;  // what the loader tolerated, or empty
  std::string error;    // the loader's, when the bytes are not a model it reads; then the
                        // keyframe is empty and `size` and `blob_id` tell the bytes apart
  uint64_t size = 0;    // of the bytes, with an error
  std::string blob_id;  // git's blob id of the bytes (blob_id), with an error
  std::string format;   // the reader's format name, when loaded
  Keyframe keyframe;    // make_keyframe with the default options, when loaded
};

// The file at `path` (a regular file; read_disk_model, with its FatalErrors for a file that is
// missing or not regular), read by the reader its extension picks; the files the model refers to
// come from its folder (disk_siblings). `limits` bounds what it may cost (meshlog.maxSize).
DiskKeyframe disk_keyframe(const std::string& path, const ReadLimits& limits);

}  // namespace meshlog
