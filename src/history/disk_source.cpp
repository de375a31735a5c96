#include "history/disk_source.hpp"

#include "history/read_disk_file.hpp"
#include "history/resolve_lfs.hpp"

namespace meshlog {

FrameBytes read_disk_model(const std::string& path, const ReadLimits& limits) {
  FrameBytes read = read_disk_file(path, limits);
  if (!read.status.ok() || !parse_lfs_pointer(read.bytes)) return read;
  return resolve_lfs(std::move(read.bytes), lfs_store_here(), false);
}

FrameSource disk_source(const std::string& name, const std::string& path,
                        const std::string& file_name, const ReadLimits& limits) {
  FrameSource src;
  src.name = name;
  src.file_name = file_name;
  src.read = [path, &limits] { return read_disk_model(path, limits); };
  src.read_sibling = disk_siblings(path, limits);
  return src;
}

FrameSource empty_source(const std::string& name) {
  FrameSource src;
  src.name = name;
  src.empty_model = true;
  return src;
}

}  // namespace meshlog
