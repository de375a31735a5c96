// note_encoding: the text of a refs/notes/meshlog note comes back as the entries it was made
// from, and a note from anywhere else — another header, cut short, a count that lies, garbage —
// is refused without a crash and without an allocation sized by a number read from it.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <memory>

#include "analysis/make_keyframe.hpp"
#include "cache/note_encoding.hpp"
#include "support/table_model.hpp"
#include "util/base64.hpp"
#include "util/byte_wire.hpp"

using namespace meshlog;
namespace fs = std::filesystem;

namespace {

// A note's text around `bundle` (the bytes after base64), as encode_note writes it.
std::string note_of_bundle(const std::string& bundle) {
  return "git-meshlog cache 1\n" + base64_lines(bundle);
}

// The bundle of a note made by encode_note.
std::string bundle_of(const std::string& note) {
  std::optional<std::string> b = base64_decode(note.substr(note.find('\n') + 1));
  REQUIRE(b);
  return *b;
}

// A cache of its own in a temporary folder, removed afterwards.
class TempCache {
 public:
  TempCache() : dir_(next_dir()) {
    fs::create_directories(dir_);
    cache_ = std::make_unique<KeyframeCache>((dir_ / "cache").string(), uint64_t(1) << 30, true);
  }
  ~TempCache() {
    cache_.reset();  // it trims its folder on the way out
    fs::remove_all(dir_);
  }
  KeyframeCache& cache() { return *cache_; }

 private:
  static fs::path next_dir() {
    static int count = 0;
    return fs::temp_directory_path() /
           ("meshlog-note-encoding-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
  }
  fs::path dir_;
  std::unique_ptr<KeyframeCache> cache_;
};

const std::string kBlob = "0123456789abcdef0123456789abcdef01234567";

std::string key_of(const std::string& blob) {
  return KeyframeCache::key(blob, "model.obj", ReadLimits{}, AnalysisOptions{});
}

std::string keyframe_entry(const std::string& key) {
  return encode_keyframe(key, {make_keyframe(test::table_model()), "obj", ""});
}

}  // namespace

TEST_CASE("note_encoding: entries come back exactly, binary bytes included", "[cache]") {
  NoteEntries entries;
  entries["blob a\nengine x\n"] = std::string("\0\1\2\xff", 4);
  entries["blob a\nengine x\ncomparisons\n"] = std::string(1000, '\x80');
  entries["empty"] = "";
  const std::string note = encode_note(entries);
  CHECK(note.starts_with("git-meshlog cache 1\n"));
  // Text that git shows and merges: lines of at most 76 characters, no control bytes.
  for (char c : note) CHECK((c == '\n' || (c >= ' ' && c < 127)));
  std::optional<NoteEntries> back = decode_note(note);
  REQUIRE(back);
  CHECK(*back == entries);
  // No entries is a note too.
  std::optional<NoteEntries> none = decode_note(encode_note({}));
  REQUIRE(none);
  CHECK(none->empty());
}

TEST_CASE("note_encoding: a note cut short, grown or changed is refused", "[cache]") {
  NoteEntries entries{{"key one", "bytes one"}, {"key two", std::string(300, 'x')}};
  const std::string note = encode_note(entries);
  const std::string bundle = bundle_of(note);
  // Cut anywhere in the bundle, or with bytes left over.
  for (size_t n = 0; n < bundle.size(); ++n) {
    INFO("cut to " << n);
    CHECK(!decode_note(note_of_bundle(bundle.substr(0, n))));
  }
  CHECK(!decode_note(note_of_bundle(bundle + "x")));
  // Cut in the text: base64 that is not whole, or a shorter bundle.
  for (size_t n = 0; n + 1 < note.size(); n += 7) {
    INFO("text cut to " << n);
    CHECK(!decode_note(note.substr(0, n)));
  }
  // Another header, garbage, no header at all.
  CHECK(!decode_note("git-meshlog cache 2\n" + note.substr(note.find('\n') + 1)));
  CHECK(!decode_note("garbage"));
  CHECK(!decode_note(""));
  CHECK(!decode_note("git-meshlog cache 1\n"));
  CHECK(!decode_note("git-meshlog cache 1\n!!!! not base64 !!!!\n"));
  CHECK(!decode_note(note_of_bundle("MLN2" + bundle.substr(4))));
}

TEST_CASE("note_encoding: counts and lengths past the end are refused before any allocation",
          "[cache]") {
  // A count of 2^64 - 1 entries, a key length of 4 GiB and an entry length of 2^63: each would
  // be an allocation (or a loop) sized by the note if it were believed.
  std::string huge_count = "MLN1";
  put<uint64_t>(huge_count, ~uint64_t(0));
  CHECK(!decode_note(note_of_bundle(huge_count)));

  std::string huge_key = "MLN1";
  put<uint64_t>(huge_key, 1);
  put<uint32_t>(huge_key, ~uint32_t(0));
  put<uint64_t>(huge_key, 0);
  CHECK(!decode_note(note_of_bundle(huge_key)));

  std::string huge_entry = "MLN1";
  put<uint64_t>(huge_entry, 1);
  put_string(huge_entry, "key");
  put<uint64_t>(huge_entry, uint64_t(1) << 63);
  huge_entry += "some bytes";
  CHECK(!decode_note(note_of_bundle(huge_entry)));

  // More entries than the bytes could hold (each takes at least 12: two lengths).
  std::string too_many = "MLN1";
  put<uint64_t>(too_many, 3);
  for (int i = 0; i < 2; ++i) {
    put_string(too_many, "");
    put<uint64_t>(too_many, 0);
  }
  CHECK(!decode_note(note_of_bundle(too_many)));
}

TEST_CASE("note_encoding: every byte flipped in turn never crashes", "[cache]") {
  NoteEntries entries{{"k", "v"}, {"key", std::string(40, 'y')}};
  const std::string bundle = bundle_of(encode_note(entries));
  for (size_t i = 0; i < bundle.size(); ++i) {
    for (unsigned char x : {0x01, 0x80, 0xff}) {
      std::string changed = bundle;
      changed[i] = char(changed[i] ^ x);
      std::optional<NoteEntries> back = decode_note(note_of_bundle(changed));
      // A flip inside a key or an entry's bytes still decodes, into other entries; one in the
      // magic or a length does not.
      if (back) CHECK(*back != entries);
      if (i < 4) CHECK(!back);
    }
  }
}

TEST_CASE("note_encoding: valid_entry takes what the log would read, nothing else", "[cache]") {
  const std::string key = key_of(kBlob);
  CHECK(valid_entry(key, keyframe_entry(key)));
  CHECK(!valid_entry(key, keyframe_entry(key_of("f" + kBlob.substr(1)))));  // another key's
  CHECK(!valid_entry(key, "garbage"));
  CHECK(!valid_entry(KeyframeCache::comparisons_key(key), "garbage"));
  CHECK(!valid_entry(key, ""));
}

TEST_CASE("note_encoding: export and import carry a version's entries between caches", "[cache]") {
  const std::string key = key_of(kBlob);
  const std::string entry = keyframe_entry(key);
  TempCache from;
  // Nothing stored: no note.
  VersionNote empty = version_note(from.cache(), key, nullptr);
  CHECK(empty.text.empty());
  CHECK(empty.entries == 0);

  from.cache().write(key, entry);
  from.cache().write(KeyframeCache::comparisons_key(key), "not a comparison list");
  // An old note of another build keeps its entry; its entry for our key gives way to ours.
  const std::string other_build = "blob " + kBlob + "\nengine another\n";
  const std::string old = encode_note({{other_build, "theirs"}, {key, "stale"}});
  VersionNote note = version_note(from.cache(), key, &old);
  CHECK(note.entries == 2);  // the invalid comparisons are left out
  CHECK(note.bytes == entry.size() + 6);
  std::optional<NoteEntries> written = decode_note(note.text);
  REQUIRE(written);
  CHECK(*written == NoteEntries{{key, entry}, {other_build, "theirs"}});

  TempCache to;
  NoteImport imported = import_note(to.cache(), kBlob, note.text);
  CHECK(imported.imported == 1);
  CHECK(imported.other_builds == 1);
  CHECK(imported.refused == 0);
  CHECK(to.cache().read(key) == entry);

  // On another blob, the entries are refused; a note that is not ours counts once.
  TempCache elsewhere;
  NoteImport moved = import_note(elsewhere.cache(), "f" + kBlob.substr(1), note.text);
  CHECK(moved.imported == 0);
  CHECK(moved.refused == 2);
  CHECK(!elsewhere.cache().read(key));
  NoteImport garbage = import_note(elsewhere.cache(), kBlob, "garbage");
  CHECK(garbage.refused == 1);
  CHECK(garbage.imported + garbage.other_builds == 0);
  // A valid-looking note whose entry bytes are not a keyframe is refused entry by entry.
  NoteImport lying = import_note(elsewhere.cache(), kBlob, encode_note({{key, "not a keyframe"}}));
  CHECK(lying.refused == 1);
  CHECK(!elsewhere.cache().read(key));
}
