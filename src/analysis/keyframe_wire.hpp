// keyframe_wire: a Keyframe as bytes and back, for the keyframe cache (cache/keyframe_cache.hpp)
// and the notes that share it. What is stored is what the analysis reads: the parts'
// descriptors, names, hierarchy and groups, and each part's welded surface, which the pair
// comparison measures distances to (compare_parts). Never the file's mesh (normals, texture
// coordinates, materials, unwelded corners).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/keyframe.hpp"
#include "analysis/surface_pool.hpp"
#include "util/bytes.hpp"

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

// "MLK3", a byte-order mark and the head's size; the head: the record's key, the keyframe without
// its surfaces, a table of the surfaces (content hash and counts), a hash of the head; then each
// surface's positions and triangles, each array 8-aligned from the record's start. Native byte
// order: a record written on a machine of the other order is refused, not misread. The head's
// hash covers the head, each surface's content hash its arrays, so a reader needs no more of a
// record than the head and the surfaces it does not have (decode_keyframe).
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

// Where a record's bytes come from: `read` copies a range out (false past its end or when
// reading fails), `whole` gives all of them in memory kept alive by their owner, 8-aligned, or
// is empty (or gives nothing) when that is not cheap.
struct RecordReader {
  uint64_t size = 0;
  std::function<bool(uint64_t offset, void* to, size_t n)> read;
  std::function<std::optional<Bytes>()> whole;
};

// The inverse, when the record is exactly one well-formed record for `key`; nothing otherwise.
// The bytes may come from another machine (a note): every count is checked against the record's
// size before anything is allocated, every index against its array, every number for finiteness,
// every surface read against its content hash. Surfaces go through `pool` when given: one the
// pool has (by content hash and counts) is taken from it and not read. New surfaces that are
// most of the record are used where they lie when `whole` gives the record (the keyframe then
// keeps it alive), else read into arrays of their own.
std::optional<StoredKeyframe> decode_keyframe(const RecordReader& source, std::string_view key,
                                              SurfacePool* pool = nullptr);
// The same for a record in memory; `owner`, when given, keeps `bytes` alive (and aligned).
std::optional<StoredKeyframe> decode_keyframe(std::string_view bytes, std::string_view key,
                                              SurfacePool* pool = nullptr,
                                              std::shared_ptr<const void> owner = nullptr);

}  // namespace meshlog
