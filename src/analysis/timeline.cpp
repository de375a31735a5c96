#include "analysis/timeline.hpp"

namespace meshlog {

std::string_view op_name(Op op) {
  switch (op) {
    case Op::added: return "added";
    case Op::deleted: return "deleted";
    case Op::duplicated: return "duplicated";
    case Op::instanced: return "instanced";
    case Op::repeated_copy: return "repeated_copy";
    case Op::translated: return "translated";
    case Op::polycount_increased: return "polycount_increased";
    case Op::polycount_decreased: return "polycount_decreased";
    case Op::size_increased: return "size_increased";
    case Op::size_decreased: return "size_decreased";
    case Op::rotated: return "rotated";
    case Op::reshaped: return "reshaped";
    case Op::model_transformed: return "model_transformed";
  }
  return "unknown";
}

}  // namespace meshlog
