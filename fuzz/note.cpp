// fuzz-note: decode_note on any text, as `git meshlog cache --import` reads a note someone else
// wrote on refs/notes/meshlog, then valid_entry on every entry it gives, as the import checks each
// before it goes into the cache. Beyond "no crash": a note it accepts encodes to a note that
// decodes to the same entries.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "cache/note_encoding.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace meshlog;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::optional<NoteEntries> entries = decode_note(text);
  if (!entries) return 0;
  for (const auto& [key, bytes] : *entries) (void)valid_entry(key, bytes);
  const std::optional<NoteEntries> back = decode_note(encode_note(*entries));
  if (!back || *back != *entries) std::abort();
  return 0;
}
