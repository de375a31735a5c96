#include "history/frame_status.hpp"

namespace meshlog {

std::string_view to_string(FrameStatus::Kind kind) {
  switch (kind) {
    case FrameStatus::Kind::ok:
      return "ok";
    case FrameStatus::Kind::unreadable:
      return "unreadable";
    case FrameStatus::Kind::lfs_pointer:
      return "lfs-pointer";
    case FrameStatus::Kind::missing:
      return "missing";
    case FrameStatus::Kind::symlink:
      return "symlink";
    case FrameStatus::Kind::deleted:
      return "deleted";
  }
  return "unreadable";
}

}  // namespace meshlog
