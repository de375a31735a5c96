// fuzz-keyframe_record: decode_keyframe on any bytes, as the keyframe cache reads a record of its
// own or one that a note brought (git meshlog cache --import), by every path the decoder has:
// without a pool, through a pool twice (the second time it has every surface, which is then not
// read), and in place from aligned memory. Beyond "no crash": the paths agree, and a record that
// is accepted encodes to one that decodes and encodes to the same bytes again.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/keyframe_wire.hpp"

namespace {

constexpr std::string_view kKey = "fuzz key";  // the key the seeds are written with

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace meshlog;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::optional<StoredKeyframe> plain = decode_keyframe(bytes, kKey);
  SurfacePool pool;
  const std::optional<StoredKeyframe> pooled = decode_keyframe(bytes, kKey, &pool);
  auto aligned = std::make_shared<std::vector<uint64_t>>((size + 7) / 8);
  if (size) std::memcpy(aligned->data(), data, size);
  const std::optional<StoredKeyframe> in_place =
      decode_keyframe(std::string_view(reinterpret_cast<const char*>(aligned->data()), size), kKey,
                      nullptr, aligned);
  if (plain.has_value() != pooled.has_value() || plain.has_value() != in_place.has_value())
    std::abort();
  if (!plain) return 0;
  const std::optional<StoredKeyframe> again = decode_keyframe(bytes, kKey, &pool);
  if (!again) std::abort();  // the pool has every surface now
  const std::string encoded = encode_keyframe(kKey, *plain);
  const std::optional<StoredKeyframe> back = decode_keyframe(encoded, kKey);
  if (!back || encode_keyframe(kKey, *back) != encoded) std::abort();
  for (const auto* other : {&pooled, &in_place, &again})
    if (encode_keyframe(kKey, **other) != encoded) std::abort();
  return 0;
}
