// keyframe_wire: a Keyframe as bytes and back, for the keyframe cache (cache/keyframe_cache.hpp)
// and the notes that share it. What is stored is what the analysis reads: the parts'
// descriptors, names, hierarchy and groups, and each part's welded surface, which the pair
// comparison measures distances to (compare_parts). Never the file's mesh (normals, texture
// coordinates, materials, unwelded corners).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/surface_pool.hpp"

namespace meshlog {

// A keyframe and what its reader said of the file.
struct StoredKeyframe {
  Keyframe keyframe;
  std::string format;   // the reader's format name
  std::string warning;  // what the reader tolerated, or empty
};

// The record's part that is the keyframe without its surfaces: every scalar of the frame, its
// names and every field of every part, in the record's order (match_digest hashes it too).
void put_descriptors(std::string& out, const Keyframe& k);

// "MLK1", a byte-order mark, the record's key, then the record, then a hash of all before it.
// Native byte order: a record written on a machine of the other order is refused, not misread.
std::string encode_keyframe(std::string_view key, const StoredKeyframe& stored);

// The same bytes as encode_keyframe, without building them: runs of bytes of its own between
// the surfaces' arrays, which are referred to where they lie (most of a big model's record, so
// the cache writes them with no copy in memory). Valid while `stored` and the record are.
struct KeyframeRecord {
  struct Run {
    const char* data;  // nullptr: own[begin, begin + size)
    size_t begin;
    size_t size;
  };
  std::string own;
  std::vector<Run> runs;
  std::vector<std::string_view> pieces() const;  // the record, in order
};
KeyframeRecord encode_keyframe_pieces(std::string_view key, const StoredKeyframe& stored);

// The inverse, when `bytes` are exactly one well-formed record for `key`; nothing otherwise. The
// bytes may come from another machine (a note): every count is checked against the bytes left
// before anything is allocated, every index against its array, every number for finiteness.
// Surfaces go through `pool` when given, to be shared with equal ones.
std::optional<StoredKeyframe> decode_keyframe(std::string_view bytes, std::string_view key,
                                              SurfacePool* pool = nullptr);

}  // namespace meshlog
