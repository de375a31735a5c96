#include "cache/note_encoding.hpp"

#include "analysis/comparison_memo.hpp"
#include "analysis/keyframe_wire.hpp"
#include "analysis/match_memo.hpp"
#include "util/base64.hpp"
#include "util/byte_wire.hpp"

namespace meshlog {

namespace {

constexpr std::string_view kNoteHeader = "git-meshlog cache 1\n";
constexpr std::string_view kBundleMagic = "MLN1";

// The least bytes one entry takes in the bundle: its key's length (uint32) and its bytes'
// length (uint64), with nothing else. The count of entries is checked against it.
constexpr size_t kLeastEntryBytes = sizeof(uint32_t) + sizeof(uint64_t);

}  // namespace

std::string encode_note(const NoteEntries& entries) {
  std::string bundle(kBundleMagic);
  put<uint64_t>(bundle, entries.size());
  for (const auto& [key, bytes] : entries) {
    put_string(bundle, key);
    put<uint64_t>(bundle, bytes.size());
    bundle += bytes;
  }
  return std::string(kNoteHeader) + base64_lines(bundle);
}

std::optional<NoteEntries> decode_note(std::string_view text) {
  if (!text.starts_with(kNoteHeader)) return std::nullopt;
  std::optional<std::string> bundle = base64_decode(text.substr(kNoteHeader.size()));
  if (!bundle || !std::string_view(*bundle).starts_with(kBundleMagic)) return std::nullopt;
  ByteReader r{std::string_view(*bundle).substr(kBundleMagic.size())};
  const uint64_t n = r.count(kLeastEntryBytes);
  NoteEntries entries;
  for (uint64_t i = 0; i < n && r.ok; ++i) {
    std::string key = r.string();
    const uint64_t size = r.count(1);
    if (!r.ok) break;
    entries[std::move(key)] = std::string(r.in.substr(0, size));
    r.in.remove_prefix(size);
  }
  if (!r.ok || !r.in.empty()) return std::nullopt;
  return entries;
}

bool valid_entry(const std::string& key, std::string_view bytes) {
  const std::string_view k = key;
  if (k.ends_with("comparisons\n")) return ComparisonMemo().decode(bytes);
  if (k.ends_with("matches\n")) return MatchMemo().decode(bytes);
  return decode_keyframe(bytes, key).has_value();
}

VersionNote version_note(KeyframeCache& cache, const std::string& key,
                         const std::string* old_note) {
  NoteEntries mine;
  for (const std::string& entry :
       {key, KeyframeCache::comparisons_key(key), KeyframeCache::matches_key(key)})
    if (std::optional<Bytes> b = cache.read(entry); b && valid_entry(entry, *b))
      mine[entry] = std::move(*b).take();
  VersionNote note;
  if (mine.empty()) return note;  // not stored (over the cache's bound, or not cacheable)
  // Entries of other builds or settings already in the note stay.
  if (old_note)
    if (std::optional<NoteEntries> old = decode_note(*old_note))
      for (auto& [entry, b] : *old) mine.emplace(entry, std::move(b));
  for (const auto& [entry, b] : mine) note.bytes += b.size();
  note.entries = mine.size();
  note.text = encode_note(mine);
  return note;
}

NoteImport import_note(KeyframeCache& cache, const std::string& object, std::string_view text) {
  NoteImport out;
  std::optional<NoteEntries> entries = decode_note(text);
  if (!entries) {
    out.refused = 1;
    return out;
  }
  const std::string prefix = "blob " + object + "\n";
  for (const auto& [key, bytes] : *entries) {
    if (!key.starts_with(prefix)) {
      ++out.refused;  // an entry for another blob than the one the note is on
    } else if (!KeyframeCache::ours(key)) {
      ++out.other_builds;
    } else if (!valid_entry(key, bytes)) {
      ++out.refused;
    } else {
      cache.write(key, bytes);
      ++out.imported;
    }
  }
  return out;
}

}  // namespace meshlog
