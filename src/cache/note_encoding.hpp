// note_encoding: one blob's keyframe cache entries as the text of a git note on
// refs/notes/meshlog, and back (`git meshlog cache --export / --import`), so that a CI job
// computes a history once and everyone who fetches the notes runs warm. A note is text because
// git shows and merges notes as text: a header line, then base64 lines of "MLN1", a count and
// (key, bytes) pairs.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "cache/keyframe_cache.hpp"

namespace meshlog {

using NoteEntries = std::map<std::string, std::string>;  // cache key -> entry bytes

// The note that holds `entries`; decode_note gives them back.
std::string encode_note(const NoteEntries& entries);

// The entries of a note made by encode_note; nothing when `text` is not a whole note of ours
// (another header, bad base64, a count or a length past the end, bytes left over). Every count
// read from the note is checked against the bytes that are left before anything is sized by it.
std::optional<NoteEntries> decode_note(std::string_view text);

// Whether `bytes` are a good entry for `key` as the log would read it: a keyframe
// (decode_keyframe), or the comparisons into its parts for a key ending in "comparisons\n".
bool valid_entry(const std::string& key, std::string_view bytes);

// What --export writes for one version, whose keyframe has the cache key `key`.
struct VersionNote {
  std::string text;    // the note; empty when the cache holds nothing of the version
  size_t entries = 0;  // in the note
  uint64_t bytes = 0;  // of those entries
};

// The version's entries in `cache` (its keyframe and the comparisons into its parts, those that
// are valid), with the entries of `old_note` (the blob's note so far, when there is one: those
// of other builds or settings) that the cache does not hold — a note of ours only.
VersionNote version_note(KeyframeCache& cache, const std::string& key, const std::string* old_note);

// What --import did with one note.
struct NoteImport {
  size_t imported = 0;      // entries written into the cache
  size_t other_builds = 0;  // entries of another build or other settings (KeyframeCache::ours)
  size_t refused = 0;       // a note that is not ours counts 1, and each entry that is for
                            // another blob than `object` or not valid (valid_entry)
};

// Writes the entries of the note `text` on the blob `object` (40 hex) that this build would
// read into `cache`.
NoteImport import_note(KeyframeCache& cache, const std::string& object, std::string_view text);

}  // namespace meshlog
