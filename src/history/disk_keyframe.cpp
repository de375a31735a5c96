#include "history/disk_keyframe.hpp"

#include "analysis/make_keyframe.hpp"
#include "git/blob_id.hpp"
#include "history/disk_source.hpp"
#include "history/read_disk_file.hpp"

namespace meshlog {

DiskKeyframe disk_keyframe(const std::string& path, const ReadLimits& limits) {
  DiskKeyframe out;
  // Without git-lfs's filter configured, git hands us a blob stored in LFS as its pointer:
  // the object comes from the store of the repository we are run in.
  FrameBytes read = read_disk_model(path, limits);
  out.status = read.status;
  if (!read.status.ok()) return out;
  // git hands a textconv driver a temporary file that keeps the extension, so the name picks
  // the reader.
  LoadResult loaded = load_mesh_from(read.bytes, path, disk_siblings(path, limits), limits);
  out.warning = std::move(loaded.warning);
  if (!loaded.ok()) {
    out.error = std::move(loaded.error);
    out.size = read.bytes.size();
    out.blob_id = blob_id(read.bytes);
    return out;
  }
  out.format = loaded.mesh.format;
  out.keyframe = make_keyframe(loaded.mesh);
  return out;
}

}  // namespace meshlog
